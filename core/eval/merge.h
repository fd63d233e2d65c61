#pragma once
// Joining the folders of a split evaluation (`eval --shard K/N`, one job of an array each) into one
// results folder: config.json without the shard, the parts' final records in shard order (their earlier
// attempts in attempts.jsonl), transcripts and images, and a summary computed from the joined records,
// which therefore equals that of an unsplit run apart from timings.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace sg {

struct MergeOutcome {
    size_t parts = 0;
    size_t records = 0;
    nlohmann::json summary;
};

// Refuses (sg::Error naming the part) parts whose configurations differ beyond "shard", a shard set
// with gaps or repeats, an id in two parts, a part without summary.json (it has not finished), and an
// out folder that already holds results.
MergeOutcome merge_runs(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out);

} // namespace sg
