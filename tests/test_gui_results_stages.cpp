// The Results browser's failure stages and ceiling columns: a wrong row's stage (stored, or computed for
// older runs), the stage filter, and sorting by target marked, visible pixels, markers and stage.
#include "results/results_view.h"

#include <catch2/catch.hpp>

using namespace sg::ui;
using nlohmann::json;

namespace {
json record(int line, bool correct, std::optional<bool> marked, int pixels, int markers) {
    json j = {{"id", std::string("q").append(std::to_string(line))},
              {"scene_id", "s"},
              {"utterance", "u"},
              {"target_id", 1},
              {"target_label", "chair"},
              {"target_labels", {"chair"}},
              {"predicted_id", correct ? 1 : 2},
              {"correct", correct}};
    if (marked)
        j["ceiling"] = {{"target_marked", *marked}, {"target_visible_pixels", pixels}, {"markers", markers}};
    return j;
}

std::vector<std::string> ids(const std::vector<ResultRow>& rows, const std::vector<size_t>& order) {
    std::vector<std::string> out;
    for (size_t i : order)
        out.push_back(rows[i].id);
    return out;
}
} // namespace

TEST_CASE("results: a wrong row's failure stage is read, or computed when the run predates it",
          "[gui][results][failure]") {
    json stored = record(1, false, true, 50, 9);
    stored["failure"] = "parse";
    CHECK(parse_result_row(stored, 1).failure == "parse");
    CHECK(parse_result_row(record(2, false, false, 0, 9), 2).failure == "not_marked"); // no field
    CHECK(parse_result_row(record(3, false, true, 40, 9), 3).failure == "choice");
    CHECK(parse_result_row(record(4, true, true, 40, 9), 4).failure.empty());
    const ResultRow r = parse_result_row(record(5, true, true, 321, 14), 5);
    CHECK(r.target_visible_pixels == 321);
    CHECK(r.markers == 14);
}

TEST_CASE("results: the stage filter keeps the wrong cases lost at that stage", "[gui][results][failure]") {
    std::vector<ResultRow> rows;
    rows.push_back(parse_result_row(record(1, false, false, 0, 5), 1)); // not_marked
    rows.push_back(parse_result_row(record(2, true, true, 30, 5), 2));
    rows.push_back(parse_result_row(record(3, false, true, 30, 5), 3)); // choice
    json no_answer = record(4, false, true, 30, 5);
    no_answer["predicted_id"] = nullptr;
    rows.push_back(parse_result_row(no_answer, 4)); // error
    ResultFilter f;
    f.failure = "not_marked";
    CHECK(filter_rows(rows, TagStore{}, f) == std::vector<size_t>{0});
    f.failure = "choice";
    CHECK(filter_rows(rows, TagStore{}, f) == std::vector<size_t>{2});
    CHECK(distinct_failures(rows) == std::vector<std::string>{"error", "not_marked", "choice"});
}

TEST_CASE("results: sorting by the ceiling columns, unrendered rows last, ties in file order",
          "[gui][results][ceiling]") {
    std::vector<ResultRow> rows;
    rows.push_back(parse_result_row(record(1, true, true, 300, 20), 1));
    rows.push_back(parse_result_row(record(2, false, std::nullopt, 0, 0), 2)); // not rendered
    rows.push_back(parse_result_row(record(3, false, false, 0, 8), 3));
    rows.push_back(parse_result_row(record(4, true, true, 90, 20), 4));
    std::vector<size_t> v = {0, 1, 2, 3};

    sort_rows(v, rows, ResultSortKey::VisiblePixels, false);
    CHECK(ids(rows, v) == std::vector<std::string>{"q3", "q4", "q1", "q2"});
    sort_rows(v, rows, ResultSortKey::VisiblePixels, true);
    CHECK(ids(rows, v) == std::vector<std::string>{"q1", "q4", "q3", "q2"});
    sort_rows(v, rows, ResultSortKey::TargetMarked, false);
    CHECK(ids(rows, v) == std::vector<std::string>{"q3", "q1", "q4", "q2"});
    sort_rows(v, rows, ResultSortKey::Markers, true);
    CHECK(ids(rows, v) == std::vector<std::string>{"q1", "q4", "q3", "q2"});
    // Stages in their order (not_marked before choice); right answers have none and go last.
    sort_rows(v, rows, ResultSortKey::Failure, false);
    CHECK(ids(rows, v) == std::vector<std::string>{"q3", "q2", "q1", "q4"});
    sort_rows(v, rows, ResultSortKey::File, false);
    CHECK(v == std::vector<size_t>{0, 1, 2, 3});

    std::vector<size_t> some = {3, 0}; // a filtered view sorts among its own rows
    sort_rows(some, rows, ResultSortKey::VisiblePixels, false);
    CHECK(some == std::vector<size_t>{3, 0});
}
