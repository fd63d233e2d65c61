#pragma once
// Queries. The split into QueryText (what an agent may see) and GroundTruth (what only the scorer may
// see) is deliberate: agents take a QueryText, so they cannot read the answer even by accident.
#include "language/query_text.h"
#include "scene/box.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sg {

struct GroundTruth {
    std::string dataset; // nr3d, sr3d, scanrefer, synth
    int target_id = -1;
    std::string target_label;
    Box gt_box;
    bool has_gt_box = false;      // false: filled from the ground-truth OLT by the runner
    std::optional<bool> unique;   // ScanRefer
    std::optional<bool> easy;     // Nr3D / Sr3D
    std::optional<bool> view_dep; // Nr3D / Sr3D
};

struct LabeledQuery {
    QueryText text;
    GroundTruth truth;
};

// One query object of the JSON Lines format; ctx ("file:line") prefixes the errors.
LabeledQuery query_from_json(const nlohmann::json& j, const std::string& ctx);

// JSON Lines in the format of shared/datasets/queries; errors name the file and line number.
std::vector<LabeledQuery> read_queries_jsonl(const std::filesystem::path& path);

} // namespace sg
