#pragma once
// The query files researchers have: the JSON Lines of shared/datasets/queries, ScanRefer's JSON
// (ScanRefer_filtered_val.json) and ReferIt3D's Nr3D CSV. A long run should not die on line 40 000 of
// a file with one bad line, so these readers skip what they cannot read and say where, instead of
// throwing; a missing or unreadable file still throws.
#include "eval/query.h"

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace sg {

struct QueryFile {
    std::string format; // jsonl, scanrefer-json, nr3d-csv
    std::vector<LabeledQuery> queries;
    std::vector<std::string> problems; // "file:line: what", one per skipped line or entry
    // ScanRefer and Nr3D files carry no boxes: the runner fills gt_box from the ground-truth OLT.
    bool has_boxes = true;
};

// By extension: .jsonl, .json (ScanRefer), .csv (Nr3D). Duplicate ids are problems (the later one
// is skipped), since results are keyed by id.
QueryFile load_query_file(const std::filesystem::path& path);

QueryFile read_queries_jsonl_lenient(const std::filesystem::path& path);
// Entries: scene_id, object_id, object_name, ann_id, description. Ids: scanrefer_<scene>_<object>_<ann>.
QueryFile read_scanrefer_json(const std::filesystem::path& path);
// Columns (by header name): stimulus_id, utterance, target_id, and scan_id (else from stimulus_id);
// instance_type gives the label. Ids: nr3d_<assignmentid> or nr3d_row<N>.
QueryFile read_nr3d_csv(const std::filesystem::path& path);

// ReferIt3D's protocol: easy when the stimulus has at most one distractor of the target's class
// ("scene0525_00-plant_pot-2-6-8": 2 objects of that class), view-dependent when the utterance has one
// of front, behind, back, right, left, facing, leftmost, rightmost, looking, across.
bool nr3d_easy_from_stimulus(const std::string& stimulus_id, const std::string& context);
bool nr3d_view_dependent(const std::string& utterance);

// One CSV record split into fields (RFC 4180 quoting; "" inside quotes is a quote). A record may span
// lines when a quoted field holds a newline, so this reads from the stream; false at end of input.
bool read_csv_record(std::istream& in, std::vector<std::string>& fields, size_t& line_number);

} // namespace sg
