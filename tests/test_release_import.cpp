// `seeground import-release`: the SeeGround release's own answers as a results folder the Results
// workspace opens, scored from the recorded boxes; bad input is an error naming the file and the field.
// (tests/release_eval checks the scores against the release's own eval scripts.)
#include "cli_runner.h"
#include "eval/release_import.h"
#include "results/results_file.h"
#include "scene_test_files.h"
#include "util/error.h"
#include "util/json_file.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace sg;
namespace fs = std::filesystem;
using Catch::Contains;
using sg::test::TempDir;
using sg::test::write_file;

namespace {

nlohmann::json answer(const std::string& query, int gt, nlohmann::json predicted, nlohmann::json pred_bbox,
                      bool easy, bool view_dep) {
    return {{"query", query},
            {"gt_id", gt},
            {"predicted_id", predicted},
            {"pred_bbox", pred_bbox},
            {"gt_bbox", {1.0, 1.0, 0.5, 1.0, 1.0, 1.0}},
            {"image_path", nullptr},
            {"parsed_query", {{"Target", "chair"}, {"Anchor", {"table", "door"}}}},
            {"explanation", "it is by the table"},
            {"easy", easy},
            {"view_dep", view_dep}};
}

// Three Nr3D answers: the target's own box, a box overlapping it by IoU 1/3 (another id), no answer.
fs::path write_nr3d_run(const TempDir& dir) {
    const nlohmann::json answers = {
        answer("the chair by the table", 3, 3, {1.0, 1.0, 0.5, 1.0, 1.0, 1.0}, true, false),
        answer("the chair left of the door", 3, 9, {1.5, 1.0, 0.5, 1.0, 1.0, 1.0}, false, true),
        answer("the lamp", 4, nullptr, nullptr, false, false)};
    write_file(dir / "run" / "pred" / "scene0001_00.json", answers.dump(4));
    write_file(dir / "gt" / "scene0001_00.json",
               R"([{"bbox_id": 3, "target": "chair", "bbox_3d": [1, 1, 0.5, 1, 1, 1]},
                   {"bbox_id": 4, "target": "lamp", "bbox_3d": [4, 4, 0.5, 1, 1, 1]}])");
    return dir / "run" / "pred";
}

std::string error_of(const ReleaseImportInput& in) {
    try {
        read_release_run(in);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("import-release writes a results folder the Results workspace opens, scored by IoU >= 0.25",
          "[release][cli]") {
    TempDir dir("release_import");
    const fs::path pred = write_nr3d_run(dir);
    write_file(dir / "queries.jsonl",
               R"({"id": "nr3d_val_00042", "dataset": "nr3d", "scene_id": "scene0001_00", "target_id": 3,)"
               R"( "utterance": "the  Chair by the table", "gt_box": [1, 1, 0.5, 1, 1, 1]})"
               "\n");
    const fs::path out = dir / "out";
    const auto r = test::run_cli("import-release " + pred.string() + " --gt-olt " + (dir / "gt").string() +
                                 " --queries " + (dir / "queries.jsonl").string() + " --out " + out.string());
    INFO(r.output);
    REQUIRE(r.exit_code == 0);

    const auto rows = ui::read_results_jsonl(out / "results.jsonl");
    REQUIRE(rows.size() == 3);
    CHECK(rows[0].id == "nr3d_val_00042"); // matched by scene, target and utterance (case, spaces aside)
    CHECK(rows[1].id == "release_scene0001_00_1");
    CHECK(rows[0].correct);
    CHECK(rows[1].correct); // IoU 1/3: a hit for the release's Nr3D scoring, though another object
    CHECK_FALSE(rows[2].correct);
    CHECK(rows[0].target_label == "chair"); // from --gt-olt
    CHECK(rows[0].parse["target"] == "chair");
    CHECK(rows[0].parse["anchors"] == nlohmann::json({"table", "door"}));
    CHECK(rows[1].predicted_id == 9);
    CHECK_FALSE(rows[2].predicted_id);
    CHECK(rows[0].easy == true);
    CHECK(rows[1].view_dep == true);

    const auto summary = read_json_file(out / "summary.json");
    CHECK(summary["accuracy"]["nr3d"]["overall"]["hits"] == 2);
    CHECK(summary["accuracy"]["nr3d"]["overall"]["total"] == 3);
    CHECK(summary["config"]["match"] == "iou25");
    const std::string md = sgtest::slurp(out / "summary.md");
    CHECK_THAT(md, Contains("IoU >= 0.25") && Contains("by object id"));
    // Without room_info/ and --olt, the inspector shows the answers on the ground-truth OLT.
    const auto roots = ui::recorded_scene_roots(out / "results.jsonl");
    REQUIRE(roots.roots.size() == 1);
    CHECK(fs::equivalent(roots.roots[0], dir / "gt"));

    // A folder that already holds results is never overwritten.
    const auto again = test::run_cli("import-release " + pred.string() + " --gt-olt " +
                                     (dir / "gt").string() + " --out " + out.string());
    CHECK(again.exit_code == 1);
    CHECK_THAT(again.output, Contains("already holds results"));
}

TEST_CASE("import-release: bad input is an error naming the file and the field", "[release][hardening]") {
    TempDir dir("release_bad");
    ReleaseImportInput in;
    in.pred_dir = dir / "nowhere";
    CHECK_THAT(error_of(in), Contains("nowhere") && Contains("no such folder"));

    in.pred_dir = dir / "pred";
    fs::create_directories(in.pred_dir);
    CHECK_THAT(error_of(in), Contains("no <scene>.json answer files"));

    write_file(in.pred_dir / "scene0001_00.json", "[{\"query\": \"the chair\", ");
    CHECK_THAT(error_of(in), Contains("scene0001_00.json"));

    nlohmann::json answers = {answer("a", 1, 1, {1, 1, 1, 1, 1, 1}, true, true),
                              answer("b", 2, 2, {1, 1, 1, 1, 1, 1}, true, true)};
    answers[1].erase("gt_bbox");
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in), Contains("scene0001_00.json[1].gt_bbox") && Contains("missing"));

    answers[1]["gt_bbox"] = {1, 2, 3};
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in),
               Contains("scene0001_00.json[1].gt_bbox") && Contains("[cx, cy, cz, dx, dy, dz]"));

    answers[1]["gt_bbox"] = {1, 1, 1, 1, 1, 1};
    answers[1]["predicted_id"] = "seven";
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in), Contains("[1].predicted_id") && Contains("integer or null"));

    answers[1]["predicted_id"] = 2;
    answers[1]["easy"] = "yes";
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in), Contains("[1].easy"));

    answers[1].erase("easy");
    answers[1].erase("view_dep");
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in), Contains("[1]") && Contains("'unique' (ScanRefer)"));

    answers[1]["unique"] = true; // a ScanRefer answer in an Nr3D run
    write_file(in.pred_dir / "scene0001_00.json", answers.dump());
    CHECK_THAT(error_of(in), Contains("[1]") && Contains("one run holds one dataset"));

    write_file(in.pred_dir / "scene0001_00.json", R"({"query": "not a list"})");
    CHECK_THAT(error_of(in), Contains("scene0001_00.json") && Contains("list of answers"));

    // The command says so on stderr with exit 1, never a crash.
    const auto r = test::run_cli("import-release " + in.pred_dir.string() + " --gt-olt " +
                                 dir.path().string() + " --out " + (dir / "out").string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Contains("error:") && Contains("scene0001_00.json"));
    const auto no_gt = test::run_cli("import-release " + in.pred_dir.string());
    CHECK(no_gt.exit_code == 1);
    CHECK_THAT(no_gt.output, Contains("--gt-olt"));
}

TEST_CASE("a room_info log gives the table and the image the release sent", "[release]") {
    // The Python text of a message list, as str(messages) writes it: the rows joined by the two
    // characters backslash and n, a label with an escaped quote.
    const std::string log =
        R"([{'role': 'system', 'content': 'x'}, {'role': 'user', 'content': [{'type': 'image_url', 'image_url': )"
        R"({'url': 'data:image;base64,iVBORw0KGgo='}}, {'type': 'text', 'text': 'table:\nObject ID: 3, Type: )"
        R"(chair, Dimensions: Width 0.50, Length 0.60, Height 1.00, Center Coordinates: X 1.00, Y -2.25, Z 0.50)"
        R"(\nObject ID: 12, Type: kid\'s bed, Dimensions: Width 1.00, Length 2.00, Height 0.40, Center )"
        R"(Coordinates: X 3.00, Y 1.00, Z 0.20\n\nmore'}]}])";
    const ReleaseRoomLog parsed = parse_release_room_log(log, "room_info/scene0001_00.txt");
    REQUIRE(parsed.table.size() == 2);
    CHECK(parsed.table[0].id == 3);
    CHECK(parsed.table[0].label == "chair");
    CHECK(parsed.table[0].box.center.y == Approx(-2.25f));
    CHECK(parsed.table[0].box.size.y == Approx(0.60f));
    CHECK(parsed.table[1].label == "kid's bed");
    CHECK(parsed.first_image == std::vector<uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
    CHECK_THROWS_WITH(parse_release_room_log("data:image;base64,abc", "room_info/x.txt"),
                      Contains("room_info/x.txt"));
}
