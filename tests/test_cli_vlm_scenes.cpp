// What a VLM run shows the model: a ScanNet scans/ folder under --scenes gives the scans' geometry under
// the OLT's objects; without it every image is a box layout, which the console, summary.md and
// config.json say. And vlm-check checks what it shows.
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "scan_folder_builder.h"
#include "scene/io.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Contains;

namespace {

// An OLT for the tiny scan whose objects are not the scan's annotation: a detector's "seat" around the
// chair (id 40) and the table under another id (41).
void write_detector_olt(const fs::path& olt) {
    test::write_file(olt / "scene0999_00.json",
                     R"([{"bbox_id": 40, "target": "seat", "bbox_3d": [0.5, 1.0, 0.5, 1.1, 2.1, 1.1]},
                         {"bbox_id": 41, "target": "table", "bbox_3d": [3.5, 3.5, 0.5, 1.0, 1.0, 1.0]}])");
}

std::string eval_args(const fs::path& dir, const std::string& url) {
    return "eval --queries " + (dir / "q.jsonl").string() + " --olt " + (dir / "olt").string() +
           " --agent vlm --model m --vlm-url " + url + " --size 160 --no-cache";
}

} // namespace

TEST_CASE("use_table_objects keeps a folder's own membership and gives a detector's box the points inside",
          "[scene][scannet]") {
    test::TempDir dir("olt_over_scan");
    Scene scan = read_scannet_folder(test::write_tiny_scan(dir, test::kIdentityAlignment));
    const Object chair = *scan.find(5);
    Object same = chair;
    same.point_indices.clear();
    Object seat;
    seat.id = 40;
    seat.label = "seat";
    seat.box = Box{{0.5f, 1.0f, 0.5f}, {1.1f, 2.1f, 1.1f}};
    use_table_objects(scan, {same, seat});
    REQUIRE(scan.objects.size() == 2);
    CHECK(scan.find(5)->point_indices == chair.point_indices);
    CHECK(scan.find(40)->point_indices == std::vector<uint32_t>{0, 1, 2, 3});
    CHECK(scan.find(7) == nullptr); // the table is not in the table given
}

TEST_CASE("eval --scenes takes a ScanNet scans/ folder - without it the model sees box layouts and is told",
          "[cli][eval][vlm][scannet]") {
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        const bool choose = req.body.find("image_url") != std::string::npos;
        res.set_content(
            sgtest::completion(choose ? "Predicted ID: 40" : R"({"Target": "seat", "Anchor": ""})"),
            "application/json");
    });
    test::TempDir dir("eval_scans");
    test::write_tiny_scan(dir, test::kIdentityAlignment); // dir/scene0999_00/scene0999_00_vh_clean_2.ply ...
    write_detector_olt(dir / "olt");
    test::write_file(dir / "q.jsonl", R"({"id": "q1", "dataset": "synth", "scene_id": "scene0999_00", )"
                                      R"("target_id": 40, "utterance": "the seat", )"
                                      R"("gt_box": [0.5, 1.0, 0.5, 1.1, 2.1, 1.1]})"
                                      "\n");

    const auto with = test::run_cli(eval_args(dir.path(), server.base_url()) + " --scenes " +
                                    dir.path().string() + " --out " + (dir / "with").string());
    INFO(with.output);
    REQUIRE(with.exit_code == 0);
    auto records = sgtest::eval_cli::read_records(dir / "with" / "results.jsonl");
    REQUIRE(records.size() == 1);
    CHECK(records[0]["render_mode"] == "mesh"); // the scan's geometry ...
    CHECK(records[0]["predicted_id"] == 40);    // ... under the OLT's objects, not the scan's annotation
    CHECK(records[0]["correct"] == true);
    CHECK(with.output.find("box layouts") == std::string::npos);
    CHECK(sgtest::slurp(dir / "with" / "summary.md").find("box layouts") == std::string::npos);
    CHECK(read_json_file(dir / "with" / "config.json")["options"]["layout"] == false);

    const auto without =
        test::run_cli(eval_args(dir.path(), server.base_url()) + " --out " + (dir / "without").string());
    INFO(without.output);
    REQUIRE(without.exit_code == 0);
    records = sgtest::eval_cli::read_records(dir / "without" / "results.jsonl");
    REQUIRE(records.size() == 1);
    CHECK(records[0]["render_mode"] == "boxes");
    CHECK_THAT(without.output, Contains("warning: The model saw box layouts") && Contains("Table 3 row b"));
    const std::string md = sgtest::slurp(dir / "without" / "summary.md");
    CHECK_THAT(md, Contains("box layouts") && Contains("--scenes") && Contains("1 boxes"));
    const auto config = read_json_file(dir / "without" / "config.json");
    CHECK(config["options"]["layout"] == true);
    CHECK_THAT(config["layout_reason"].get<std::string>(), Contains("no --scenes"));
    CHECK(read_json_file(dir / "without" / "summary.json")["rendered"]["boxes"] == 1);
}

TEST_CASE("vlm-check's default query is about the default scene, and a working server passes it",
          "[cli][vlm]") {
    const auto scenes = fs::path(SG_SOURCE_DIR) / "data" / "scenes";
    const auto index = read_json_file(scenes / "index.json");
    const fs::path first = scenes / index["scenes"][0]["path"].get<std::string>();
    const auto query = nlohmann::json::parse(
        sgtest::slurp(first / "queries.jsonl").substr(0, sgtest::slurp(first / "queries.jsonl").find('\n')));
    const Scene scene = load_scene(first);
    REQUIRE(scene.find(query["target_id"].get<int>()));
    CHECK(scene.find(query["target_id"].get<int>())->label == query["target_label"]);

    sgtest::TestServer server([&](const httplib::Request& req, httplib::Response& res, int) {
        const bool choose = req.body.find("image_url") != std::string::npos;
        res.set_content(sgtest::completion(choose ? sgtest::eval_cli::stand_in_answer(req)
                                                  : R"({"Target": ")" +
                                                        query["target_label"].get<std::string>() +
                                                        R"(", "Anchor": ""})"),
                        "application/json");
    });
    test::TempDir dir("vlm_check_default");
    const auto r = test::run_cli("vlm-check --vlm-url " + server.base_url() + " --model m --size 300 --out " +
                                 (dir / "o").string());
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output,
               Contains("query: " + query["utterance"].get<std::string>()) && Contains("check: ok"));
    const auto got = server.received();
    REQUIRE(!got.empty());
    CHECK(got.front().body.find(query["utterance"].get<std::string>()) != std::string::npos);
}

TEST_CASE("vlm-check fails when the parse names no target or the answer is not a marked id", "[cli][vlm]") {
    test::TempDir dir("vlm_check_fails");
    SECTION("parse without a target") {
        sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
            const bool choose = req.body.find("image_url") != std::string::npos;
            res.set_content(
                sgtest::completion(choose ? sgtest::eval_cli::stand_in_answer(req) : "I like turtles."),
                "application/json");
        });
        const auto r = test::run_cli("vlm-check --vlm-url " + server.base_url() +
                                     " --model m --size 300 --out " + (dir / "p").string());
        INFO(r.output);
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.output, Contains("check: FAILED: the parse answer names no target"));
    }
    SECTION("an id that is not marked") {
        sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
            const bool choose = req.body.find("image_url") != std::string::npos;
            res.set_content(
                sgtest::completion(choose ? "Predicted ID: 987" : R"({"Target": "window", "Anchor": ""})"),
                "application/json");
        });
        const auto r = test::run_cli("vlm-check --vlm-url " + server.base_url() +
                                     " --model m --size 300 --out " + (dir / "c").string());
        INFO(r.output);
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.output, Contains("check: FAILED") && Contains("987"));
    }
}
