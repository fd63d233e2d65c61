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

TEST_CASE("several tags and a note per case are saved next to the results at once and read back") {
    const fs::path results = temp_file("t.jsonl", kRows);
    const fs::path path = tags_path_for(results);
    fs::remove(path);
    CHECK(path.filename() == "t.jsonl.tags.json");
    {
        TagStore store(path);
        CHECK(store.all().empty());
        store.toggle("b", ErrorTag::Attr);
        store.toggle("b", ErrorTag::Rel);
        store.set_note("b", "the red and white stripes");
        store.toggle("c", ErrorTag::Loc);
        store.toggle("c", ErrorTag::Loc); // toggled off again: c has nothing left
        store.set_note("a", "right, but by luck");
        store.clear("a");
    }
    TagStore again(path);
    CHECK(again.tags("b") == std::vector<ErrorTag>{ErrorTag::Rel, ErrorTag::Attr}); // in kAllTags order
    CHECK(again.note("b") == "the red and white stripes");
    CHECK(again.tags("c").empty());
    CHECK(again.all().count("c") == 0);
    CHECK(again.all().count("a") == 0);
    const auto rows = read_results_jsonl(results);
    const TagCounts counts = count_tags(rows, again);
    CHECK(counts.by_tag[size_t(ErrorTag::Rel)] == 1);
    CHECK(counts.by_tag[size_t(ErrorTag::Attr)] == 1);
    CHECK(counts.untagged_wrong == 1); // c is wrong and untagged; a is right
    ResultFilter f;
    f.tag = "Attr";
    CHECK(filter_rows(rows, again, f) == std::vector<size_t>{1});
    f.tag = "untagged";
    CHECK(filter_rows(rows, again, f) == std::vector<size_t>{0, 2});
}

TEST_CASE("a version 1 tags file (one tag per case) still reads") {
    const fs::path p =
        temp_file("v1.jsonl.tags.json", R"({"version": 1, "tags": {"b": "Cls", "c": "View"}})");
    const TagStore store(p);
    CHECK(store.tags("b") == std::vector<ErrorTag>{ErrorTag::Cls});
    CHECK(store.tags("c") == std::vector<ErrorTag>{ErrorTag::View});
    CHECK(store.note("b").empty());
}

TEST_CASE("tags export as CSV: the annotated cases in results order, fields quoted where needed") {
    const fs::path results = temp_file("csv.jsonl", kRows);
    fs::remove(tags_path_for(results));
    TagStore store(tags_path_for(results));
    store.toggle("c", ErrorTag::View);
    store.toggle("b", ErrorTag::Rel);
    store.toggle("b", ErrorTag::Attr);
    store.set_note("b", "stripes, \"red\" and white");
    const fs::path csv = tags_csv_path_for(results);
    CHECK(csv.filename() == "csv.jsonl.tags.csv");
    CHECK(write_tags_csv(csv, read_results_jsonl(results), store) == 2);
    std::ifstream in(csv);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
        lines.push_back(l);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "id,scene_id,utterance,target_id,predicted_id,correct,tags,note");
    CHECK(lines[1] == R"(b,s1,the left table,1,2,false,Rel;Attr,"stripes, ""red"" and white")");
    CHECK(lines[2] == "c,s2,a bed,5,,false,View,");
}

TEST_CASE("a run's config.json names its scene folders: beside the results first, then as recorded") {
    const fs::path dir = fs::temp_directory_path() / "sg_gui_config_roots";
    fs::remove_all(dir);
    fs::create_directories(dir / "run" / "olt");
    fs::create_directories(dir / "elsewhere" / "scenes");
    fs::create_directories(dir / "elsewhere" / "olt");
    const fs::path results = dir / "run" / "results.jsonl";
    std::ofstream(results) << kRows;
    CHECK(recorded_scene_roots(results).roots.empty()); // no config.json: nothing recorded
    // Recorded absolute, as seeground eval writes them; the run's own olt/ (moved with it) comes first.
    std::ofstream(dir / "run" / "config.json") << nlohmann::json{
        {"scenes", (dir / "elsewhere" / "scenes").string()},
        {"olt", (dir / "elsewhere" / "olt").string()}}.dump();
    auto r = recorded_scene_roots(results);
    CHECK(r.error.empty());
    CHECK(r.roots == std::vector<fs::path>{dir / "elsewhere" / "scenes", dir / "run" / "olt",
                                           dir / "elsewhere" / "olt"});
    // A relative record is relative to the results' folder.
    std::ofstream(dir / "run" / "config.json") << R"({"scenes": "", "olt": "olt"})";
    r = recorded_scene_roots(results);
    CHECK(r.roots == std::vector<fs::path>{dir / "run" / "olt"});
    std::ofstream(dir / "run" / "config.json") << "{not json";
    r = recorded_scene_roots(results);
    CHECK(r.roots.empty());
    CHECK_THAT(r.error, Catch::Contains("config.json"));
}

TEST_CASE("a corrupt tags file is an error naming it, not silently emptied") {
    const fs::path p = temp_file("x.jsonl.tags.json", R"({"version": 1, "tags": {"a": "Nope"}})");
    CHECK_THROWS_WITH(TagStore(p), Catch::Contains("x.jsonl.tags.json") && Catch::Contains("Nope"));
    const fs::path p2 =
        temp_file("y.jsonl.tags.json", R"({"version": 2, "cases": {"a": {"tags": ["Rel", "Huh"]}}})");
    CHECK_THROWS_WITH(TagStore(p2), Catch::Contains("y.jsonl.tags.json") && Catch::Contains("Huh"));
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

TEST_CASE("results: the prompt ceiling of each case is read, shown as a share and filterable",
          "[gui][results][ceiling]") {
    using namespace sg::ui;
    auto row = [](int line, std::optional<bool> marked) {
        nlohmann::json j = {{"id", "q" + std::to_string(line)}, {"scene_id", "s"},      {"utterance", "u"},
                            {"target_id", 1},                   {"predicted_id", 1}, {"correct", true}};
        if (marked) j["ceiling"] = {{"target_marked", *marked}, {"markers", 12}};
        return parse_result_row(j, line);
    };
    const std::vector<ResultRow> rows{row(1, true), row(2, false), row(3, std::nullopt), row(4, true)};
    CHECK(rows[1].target_marked == false);
    CHECK(rows[0].markers == 12);
    CHECK_FALSE(rows[2].target_marked);
    const CeilingShare c = ceiling_share(rows);
    CHECK(c.rendered == 3);
    CHECK(c.target_marked == 2);
    ResultFilter f;
    f.target_not_marked = true;
    CHECK(filter_rows(rows, TagStore{}, f) == std::vector<size_t>{1});
}
