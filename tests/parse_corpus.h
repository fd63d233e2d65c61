#pragma once
// The golden parse corpus: every dev utterance of Nr3D and ScanRefer (../shared/datasets) and the
// offline parser's QueryStructure for it, parsed against the labels of its scene's ground-truth object
// table. The checked-in files (tests/golden/parse_corpus/<dataset>.jsonl) hold no dataset text: each
// line is the query id, a short hash of the utterance (a changed dataset shows as a changed hash) and
// the parse. Parser changes are reviewed as diffs of these files: `make parse-corpus` rewrites them and
// prints every changed parse beside its utterance.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sg::test {

struct CorpusEntry {
    std::string id;
    std::string utterance_hash;
    std::string parse; // QueryStructure JSON without the keys that hold their defaults, keys sorted
};

struct CorpusQuery {
    std::string id, utterance, scene_id;
};

// The dev queries of one dataset ("nr3d", "scanrefer") under `datasets`.
std::vector<CorpusQuery> read_corpus_queries(const std::filesystem::path& datasets,
                                             const std::string& dataset);
// Each query parsed against its scene's labels (olt/<dataset>/gt).
std::vector<CorpusEntry> parse_corpus(const std::filesystem::path& datasets, const std::string& dataset,
                                      const std::vector<CorpusQuery>& queries);

std::string utterance_hash(const std::string& utterance);
std::filesystem::path corpus_file(const std::string& dataset);
// Keyed by id; a missing file reads as empty.
std::map<std::string, CorpusEntry> read_corpus(const std::filesystem::path& file);
void write_corpus(const std::filesystem::path& file, const std::vector<CorpusEntry>& entries);

// What changed from `golden` to `current`, one block per query with its utterance; empty when equal.
// At most `limit` blocks are written out, the count of all of them is returned in `changed`.
std::string corpus_diff(const std::map<std::string, CorpusEntry>& golden,
                        const std::vector<CorpusEntry>& current, const std::vector<CorpusQuery>& queries,
                        size_t limit, size_t& changed);

} // namespace sg::test
