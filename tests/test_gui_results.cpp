// The Results browser's model: reading results files, filtering, per-split accuracy and error tags.
#include "results/results_view.h"
#include "util/error.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace sg;
using namespace sg::ui;
namespace fs = std::filesystem;

namespace {
fs::path temp_file(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "sg_gui_results_test";
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
}

const char* kRows =
    R"({"id": "a", "scene_id": "s1", "utterance": "the chair", "target_id": 3, "predicted_id": 3, "correct": true, "dataset": "nr3d", "easy": true, "view_dep": false, "target_label": "chair"}
{"id": "b", "scene_id": "s1", "utterance": "the left table", "target_id": 1, "predicted_id": 2, "id_match": false, "dataset": "nr3d", "easy": false, "view_dep": true, "target_label": "table", "parse": {"target": "table", "anchors": []}}

{"id": "c", "scene_id": "s2", "utterance": "a bed", "target_id": 5, "predicted_id": null, "dataset": "scanrefer", "unique": true, "target_label": "bed"}
)";
} // namespace

TEST_CASE("results rows read correct, id_match or a computed match, and a null prediction") {
    const auto rows = read_results_jsonl(temp_file("r.jsonl", kRows));
    REQUIRE(rows.size() == 3);
    CHECK(rows[0].correct);
    CHECK_FALSE(rows[1].correct);
    CHECK(rows[1].parse.is_object());
    CHECK_FALSE(rows[2].predicted_id.has_value());
    CHECK_FALSE(rows[2].correct);
    CHECK(rows[2].line == 4); // the blank line still counts, so messages point at the right line
    CHECK(rows[1].splits() == std::vector<std::string>{"nr3d", "hard", "view-dep"});
    CHECK(rows[2].splits() == std::vector<std::string>{"scanrefer", "unique"});
}

TEST_CASE("a half-written last line is skipped, a bad line elsewhere names the file and line") {
    const std::string good =
        R"({"id": "a", "scene_id": "s", "utterance": "u", "target_id": 1, "predicted_id": 1})";
    CHECK(read_results_jsonl(temp_file("cut.jsonl", good + "\n{\"id\": \"b\", \"sce")).size() == 1);
    try {
        read_results_jsonl(temp_file("bad.jsonl", "{oops\n" + good + "\n"));
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("bad.jsonl") && Catch::Contains("line 1"));
    }
    try {
        read_results_jsonl(temp_file("missing.jsonl", good + "\n{\"id\": \"b\", \"scene_id\": \"s\"}\n"));
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("line 2") && Catch::Contains("utterance"));
    }
}

TEST_CASE("filters combine wrong-only, split, scene, label text and tag") {
    const auto rows = read_results_jsonl(temp_file("f.jsonl", kRows));
    TagStore tags;
    ResultFilter f;
    CHECK(filter_rows(rows, tags, f).size() == 3);
    f.wrong_only = true;
    CHECK(filter_rows(rows, tags, f) == std::vector<size_t>{1, 2});
    f.split = "view-dep";
    CHECK(filter_rows(rows, tags, f) == std::vector<size_t>{1});
    f = {};
    f.scene = "s2";
    CHECK(filter_rows(rows, tags, f) == std::vector<size_t>{2});
    f = {};
    f.label = "LEFT"; // words of the utterance count, case-insensitively
    CHECK(filter_rows(rows, tags, f) == std::vector<size_t>{1});
    f = {};
    f.tag = "untagged";
    CHECK(filter_rows(rows, tags, f).size() == 3);
}

TEST_CASE("accuracy by split starts with all and orders datasets before difficulty") {
    const auto acc = accuracy_by_split(read_results_jsonl(temp_file("a.jsonl", kRows)));
    REQUIRE(acc.size() >= 4);
    CHECK(acc[0].split == "all");
    CHECK(acc[0].total == 3);
    CHECK(acc[0].correct == 1);
    CHECK(acc[1].split == "nr3d");
    CHECK(acc[1].percent() == Approx(50.0));
    CHECK(acc[2].split == "scanrefer");
}

TEST_CASE("tags are saved next to the results at once and read back") {
    const fs::path results = temp_file("t.jsonl", kRows);
    const fs::path path = tags_path_for(results);
    fs::remove(path);
    CHECK(path.filename() == "t.jsonl.tags.json");
    {
        TagStore store(path);
        CHECK(store.all().empty());
        store.set("b", ErrorTag::Rel);
        store.set("c", ErrorTag::Loc);
        store.set("c", std::nullopt);
    }
    TagStore again(path);
    CHECK(again.get("b") == ErrorTag::Rel);
    CHECK_FALSE(again.get("c").has_value());
    const auto rows = read_results_jsonl(results);
    const TagCounts counts = count_tags(rows, again);
    CHECK(counts.by_tag[size_t(ErrorTag::Rel)] == 1);
    CHECK(counts.untagged_wrong == 1); // c is wrong and untagged; a is right
}

TEST_CASE("a corrupt tags file is an error naming it, not silently emptied") {
    const fs::path p = temp_file("x.jsonl.tags.json", R"({"version": 1, "tags": {"a": "Nope"}})");
    CHECK_THROWS_WITH(TagStore(p), Catch::Contains("x.jsonl.tags.json") && Catch::Contains("Nope"));
}

TEST_CASE("rows without split flags take them from the queries they were run from") {
    auto rows = read_results_jsonl(temp_file(
        "noflags.jsonl",
        R"({"id": "q1", "scene_id": "s", "utterance": "u", "target_id": 1, "predicted_id": 1, "id_match": true})"
        "\n"));
    LabeledQuery q;
    q.text.id = "q1";
    q.truth.dataset = "synth";
    q.truth.target_label = "lamp";
    q.truth.easy = true;
    q.truth.view_dep = false;
    CHECK(fill_from_queries(rows, {q}) == 1);
    CHECK(rows[0].splits() == std::vector<std::string>{"synth", "easy", "view-indep"});
    CHECK(rows[0].target_label == "lamp");
}
