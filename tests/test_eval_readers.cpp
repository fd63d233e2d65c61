// Query-file readers: ScanRefer JSON, Nr3D CSV, lenient JSONL; bad lines are reported with where
// they are and skipped, and the agent-facing query type holds no truth.
#include "agent/agent.h"
#include "eval/dataset_readers.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace sg;

namespace {
std::filesystem::path write(const sgtest::TempDir& dir, const std::string& name, const std::string& text) {
    const auto p = dir.path() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

bool mentions(const std::vector<std::string>& problems, const std::string& part) {
    for (const auto& p : problems)
        if (p.find(part) != std::string::npos) return true;
    return false;
}

template <class T>
concept SeesTruth = requires(T t) {
    t.target_id;
}
|| requires(T t) {
    t.target_label;
}
|| requires(T t) {
    t.gt_box;
};
} // namespace

TEST_CASE("agents get a query type that cannot hold the answer", "[eval]") {
    static_assert(!SeesTruth<QueryText>, "QueryText must not carry target_id, target_label or gt_box");
    static_assert(SeesTruth<GroundTruth>);
    // parse() and choose() take only the QueryText (ChoiceContext holds a QueryText reference).
    static_assert(std::is_same_v<decltype(ChoiceContext::query), const QueryText&>);
    SUCCEED();
}

TEST_CASE("ScanRefer JSON: ids from scene - object and annotation - bad entries reported by index",
          "[eval]") {
    sgtest::TempDir dir("scanrefer");
    const auto path = write(dir, "ScanRefer_val.json", R"([
      {"scene_id": "scene0011_00", "object_id": "5", "object_name": "trash_can", "ann_id": "0",
       "description": "this is a black trash can next to the desk ."},
      {"scene_id": "scene0011_00", "object_id": 7, "object_name": "chair", "ann_id": 1},
      {"scene_id": "scene0011_00", "object_id": "5", "object_name": "trash_can", "ann_id": "0",
       "description": "a repeated annotation"},
      {"scene_id": "scene0012_00", "object_id": "x", "object_name": "desk", "ann_id": "0", "description": "d"}
    ])");
    const QueryFile f = load_query_file(path);
    CHECK(f.format == "scanrefer-json");
    CHECK_FALSE(f.has_boxes);
    REQUIRE(f.queries.size() == 1);
    CHECK(f.queries[0].text.id == "scanrefer_scene0011_00_5_0");
    CHECK(f.queries[0].truth.target_id == 5);
    CHECK(f.queries[0].truth.target_label == "trash can");
    CHECK(f.queries[0].truth.dataset == "scanrefer");
    CHECK(mentions(f.problems, "[1].description: missing"));
    CHECK(mentions(f.problems, "duplicate id 'scanrefer_scene0011_00_5_0'"));
    CHECK(mentions(f.problems, "[3].object_id"));
}

TEST_CASE("ScanRefer JSON that is not an array is a clear error naming the file", "[eval]") {
    sgtest::TempDir dir("scanrefer-bad");
    const auto path = write(dir, "broken.json", "{\"scene_id\": ");
    CHECK_THROWS_WITH(load_query_file(path),
                      Catch::Contains("broken.json") && Catch::Contains("invalid JSON"));
    CHECK_THROWS_WITH(load_query_file(dir.path() / "missing.json"), Catch::Contains("no such file"));
}

TEST_CASE("Nr3D CSV: quoted fields - easy from the stimulus id - view dependence from the words", "[eval]") {
    sgtest::TempDir dir("nr3d");
    const auto path =
        write(dir, "nr3d.csv",
              "assignmentid,stimulus_id,utterance,correct_guess,scan_id,instance_type,target_id\n"
              "a1,scene0525_00-plant_pot-2-6-8,\"the plant, on the left\",True,scene0525_00,plant_pot,6\n"
              "a2,scene0525_00-chair-5-3-1-2-4-7,\"the \"\"big\"\" chair\nnear the door\",True,,chair,3\n"
              "a3,scene0525_00-chair-5-3,too,few\n"
              "a1,scene0525_00-plant_pot-2-6-8,duplicate,True,scene0525_00,plant_pot,6\n"
              "a4,scene0600_00-lamp-3-1-2-4,the lamp you see when looking from the bed,True,"
              "scene0600_00,lamp,1\n");
    const QueryFile f = load_query_file(path);
    CHECK(f.format == "nr3d-csv");
    REQUIRE(f.queries.size() == 3);
    const auto& plant = f.queries[0];
    CHECK(plant.text.id == "nr3d_a1");
    CHECK(plant.text.utterance == "the plant, on the left");
    CHECK(plant.truth.target_label == "plant pot");
    CHECK(plant.truth.easy == true);
    CHECK(plant.truth.view_dep == true);
    const auto& chair = f.queries[1];
    CHECK(chair.text.utterance == "the \"big\" chair\nnear the door");
    CHECK(chair.text.scene_id == "scene0525_00"); // from the stimulus when scan_id is empty
    CHECK(chair.truth.easy == false);
    CHECK(chair.truth.view_dep == false);
    CHECK(f.queries[2].truth.view_dep == true); // "looking"
    CHECK(mentions(f.problems, "nr3d.csv:5: 4 fields, the header has 7"));
    CHECK(mentions(f.problems, "duplicate id 'nr3d_a1'"));
}

TEST_CASE("Nr3D CSV without the needed columns names the column", "[eval]") {
    sgtest::TempDir dir("nr3d-cols");
    const auto path = write(dir, "x.csv", "stimulus_id,utterance\nscene0-a-2-1-3,hi\n");
    CHECK_THROWS_WITH(load_query_file(path), Catch::Contains("x.csv:1") && Catch::Contains("target_id"));
}

TEST_CASE("view dependence is by whole words", "[eval]") {
    CHECK(nr3d_view_dependent("The chair on the LEFT."));
    CHECK(nr3d_view_dependent("facing the bed, the rightmost lamp"));
    CHECK_FALSE(nr3d_view_dependent("the leftover box near the frontier"));
    CHECK_FALSE(nr3d_view_dependent("the biggest table"));
}

TEST_CASE("JSON Lines: a malformed line is reported with its number and the rest is read", "[eval]") {
    sgtest::TempDir dir("jsonl");
    const auto path =
        write(dir, "q.jsonl",
              "{\"id\": \"q1\", \"scene_id\": \"s\", \"utterance\": \"the chair\", \"target_id\": 1}\n"
              "{\"id\": \"q2\", \"scene_id\": \"s\", \"utterance\": \n"
              "\n"
              "{\"id\": \"q1\", \"scene_id\": \"s\", \"utterance\": \"again\", \"target_id\": 2}\n"
              "{\"id\": \"q3\", \"scene_id\": \"s\", \"utterance\": \"the desk\"}\n"
              "{\"id\": \"q4\", \"scene_id\": \"s\", \"utterance\": \"the lamp\", \"target_id\": 4,"
              " \"gt_box\": [0, 0, 0, 1, 1, 1]}\n");
    const QueryFile f = load_query_file(path);
    REQUIRE(f.queries.size() == 2);
    CHECK(f.queries[0].text.id == "q1");
    CHECK(f.queries[1].truth.has_gt_box);
    CHECK_FALSE(f.has_boxes);
    CHECK(mentions(f.problems, "q.jsonl:2: invalid JSON"));
    CHECK(mentions(f.problems, "q.jsonl:4: duplicate id 'q1' (first at"));
    CHECK(mentions(f.problems, "q.jsonl:5.target_id"));
}

TEST_CASE("CSV records: commas and newlines inside quotes - an unterminated quote is an error", "[eval]") {
    std::istringstream in("a,\"b,c\",\"d\ne\"\r\nx\n\"open");
    std::vector<std::string> f;
    size_t line = 0;
    REQUIRE(read_csv_record(in, f, line));
    CHECK(f == std::vector<std::string>{"a", "b,c", "d\ne"});
    CHECK(line == 2);
    REQUIRE(read_csv_record(in, f, line));
    CHECK(f == std::vector<std::string>{"x"});
    CHECK_THROWS_WITH(read_csv_record(in, f, line), Catch::Contains("unterminated"));
}
