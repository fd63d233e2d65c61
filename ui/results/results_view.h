#pragma once
// What the Results browser filters by and the numbers its chart shows, kept free of widgets so the
// tests can check them.
#include "results/results_file.h"
#include "results/tags.h"

#include <array>
#include <string>
#include <vector>

namespace sg::ui {

struct ResultFilter {
    bool wrong_only = false;
    bool target_not_marked = false; // only cases whose image gave the target no legible marker
    std::string split;              // "" = all, else one of ResultRow::splits()
    std::string label;              // substring of the target label or the utterance, case-insensitive
    std::string scene;              // "" = all scenes
    std::string tag;                // "" = any, "untagged", or a tag name
    std::string failure;            // "" = any, else a failure stage: only the wrong cases lost at that stage
};

std::vector<size_t> filter_rows(const std::vector<ResultRow>& rows, const TagStore& tags,
                                const ResultFilter& filter);

// The table's sortable columns. File keeps the results' order; rows without a ceiling (not rendered)
// sort below every rendered one on the ceiling columns, either way; ties keep the file's order.
enum class ResultSortKey { File, TargetMarked, VisiblePixels, Markers, Failure };
void sort_rows(std::vector<size_t>& visible, const std::vector<ResultRow>& rows, ResultSortKey key,
               bool descending);

// The failure stages present among the rows, in the stages' order (for the filter's choices).
std::vector<std::string> distinct_failures(const std::vector<ResultRow>& rows);

struct SplitAccuracy {
    std::string split;
    int total = 0, correct = 0;
    [[nodiscard]] double percent() const { return total ? 100.0 * correct / total : 0.0; }
};
// The share of rendered cases whose target got a legible marker: what any agent could at best get right.
struct CeilingShare {
    int rendered = 0, target_marked = 0;
    [[nodiscard]] double percent() const { return rendered ? 100.0 * target_marked / rendered : 0.0; }
};
CeilingShare ceiling_share(const std::vector<ResultRow>& rows);

// "all" first, then every split that occurs, in a stable, readable order.
std::vector<SplitAccuracy> accuracy_by_split(const std::vector<ResultRow>& rows);

struct TagCounts {
    std::array<int, kAllTags.size()> by_tag{};
    int untagged_wrong = 0; // wrong answers nobody has tagged yet: the work left
};
TagCounts count_tags(const std::vector<ResultRow>& rows, const TagStore& tags);

// The tagged or annotated cases as CSV (id, scene_id, utterance, target_id, predicted_id, correct, tags
// joined by ';', note), in the results' order; returns how many rows were written. Throws sg::Error.
std::filesystem::path tags_csv_path_for(const std::filesystem::path& results); // <results>.tags.csv
size_t write_tags_csv(const std::filesystem::path& csv, const std::vector<ResultRow>& rows,
                      const TagStore& tags);

std::vector<std::string> distinct_scenes(const std::vector<ResultRow>& rows);
std::vector<std::string> distinct_splits(const std::vector<ResultRow>& rows);

} // namespace sg::ui
