// One replay, used everywhere (eval/replay.h): a case of a finished run grounded again with the run's
// config.json, OLT, scene folders and record, by `seeground replay`, `figure --results`, the inspector's
// Results workspace and Python; and whether it equals the record.
#include "cli_runner.h"
#include "eval/replay.h"
#include "eval_cli_fixture.h"
#include "image/image.h"
#include "render/renderer.h"
#include "scene/io.h"
#include "scene_test_files.h"
#include "shell/actions.h"
#include "shell/run_settings.h"
#include "test_skip.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

using namespace sg;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path kScenes = fs::path(SG_SOURCE_DIR) / "data" / "scenes";

std::string q(const fs::path& p) {
    return sgtest::eval_cli::quoted(p);
}

// Replays every record of the run in-process with the run's own agent; returns how many equal theirs.
size_t replay_all(const fs::path& run_dir, size_t expected) {
    const RecordedRun run = load_run(run_dir);
    const auto records = sgtest::eval_cli::read_records(run_dir / "results.jsonl");
    REQUIRE(records.size() == expected);
    auto renderer = make_renderer();
    size_t equal = 0;
    for (const auto& r : records) {
        const ReplayedCase c = replay_case(run, r["id"].get<std::string>(), {}, renderer.get());
        std::string differ;
        for (const auto& f : c.fields)
            if (f.known && !f.equal) differ += f.name + ": " + f.recorded + " vs " + f.replayed + "; ";
        INFO(r["id"].get<std::string>() << " " << differ);
        CHECK(c.equal());
        equal += c.equal();
        CHECK(c.scene.get() == run.scene(r["scene_id"].get<std::string>()).get());
    }
    return equal;
}

// A run over the shipped scenes with settings other than the defaults.
fs::path shipped_run(const test::TempDir& dir, size_t limit, const std::string& extra = "") {
    const auto set = sgtest::eval_cli::shipped_queries(dir.path(), limit);
    const fs::path out = dir / "run";
    const auto r =
        test::run_cli("eval --queries " + q(set.queries) + " --olt " + q(set.olt) + " --scenes " +
                      q(kScenes) + " --placement paper --size 160 --render --out " + q(out) + " " + extra);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return out;
}

} // namespace

TEST_CASE("replay: a run's case grounded again with its config.json equals its record, field by field",
          "[cli][replay]") {
    test::TempDir dir("replay_cli");
    const fs::path run = shipped_run(dir, 3);
    const auto records = sgtest::eval_cli::read_records(run / "results.jsonl");
    REQUIRE(records.size() == 3);
    CHECK(records[0].contains("camera")); // the view the agent saw, recorded for the replay
    const RecordedRun loaded = load_run(run);
    CHECK(loaded.options.view_options.placement == Placement::Paper);
    CHECK(loaded.options.view_options.width == 160);
    CHECK(loaded.complete);

    const std::string id = records[1]["id"];
    const auto r = test::run_cli("replay " + q(run) + " --id " + id + " --out " + q(dir / "rp"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Contains("replay equals the record") && Contains("camera") &&
                             Contains("marked ids") && Contains("answer") && Contains("offline agent"));
    CHECK(read_png(dir / "rp" / "prompted.png").width == 160);
    CHECK(read_json_file(dir / "rp" / "replay.json")["equal"] == true);
    CHECK(read_json_file(dir / "rp" / "result.json")["query"]["id"] == id);
    CHECK(replay_all(run, 3) == 3);

    // A config.json that says the run was made otherwise: the replay follows it, so it differs.
    nlohmann::json config = read_json_file(run / "config.json");
    config["options"]["size"] = {200, 200};
    test::write_file(run / "config.json", config.dump());
    const auto other = test::run_cli("replay " + q(run) + " --id " + id + " --out " + q(dir / "rp2"));
    INFO(other.output);
    CHECK(other.exit_code == 1);
    CHECK_THAT(other.output, Contains("camera") && Contains("DIFFERS") && Contains("replay differs"));

    // Errors are 2, naming what is wrong.
    const auto missing = test::run_cli("replay " + q(run) + " --id nope --out " + q(dir / "rp3"));
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.output, Contains("results.jsonl") && Contains("no record with id 'nope'"));
    config["options"]["placement"] = "sideways";
    test::write_file(run / "config.json", config.dump());
    const auto bad = test::run_cli("replay " + q(run) + " --id " + id + " --out " + q(dir / "rp4"));
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.output, Contains("config.json options.placement"));
    fs::remove(run / "config.json");
    const auto none = test::run_cli("replay " + q(run) + " --id " + id + " --out " + q(dir / "rp5"));
    CHECK(none.exit_code == 2);
    CHECK_THAT(none.output, Contains("config.json: missing"));
    CHECK(test::run_cli("replay " + q(run)).exit_code == 2); // no --id
}

TEST_CASE("replay: 20 of 20 ScanRefer cases on the predicted OLT with non-default settings equal their "
          "records (skipped without ../shared/datasets)",
          "[cli][replay][data]") {
    const fs::path data = test::shared_datasets();
    if (!fs::exists(data / "olt" / "scanrefer" / "pred")) SG_SKIP_TEST("no " << data.string());
    test::TempDir dir("replay_scanrefer");
    const fs::path run = dir / "run";
    const auto r = test::run_cli(
        "eval --queries " + q(data / "queries" / "scanrefer_val_dev.jsonl") + " --olt " +
        q(data / "olt" / "scanrefer" / "pred") + " --gt-olt " + q(data / "olt" / "scanrefer" / "gt") +
        " --placement paper --size 680 --ranked-olt --render --limit 20 --jobs 2 --out " + q(run));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(replay_all(run, 20) == 20);

    // figure --results draws the case with the run's detector boxes: the answer it names is the record's.
    const auto records = sgtest::eval_cli::read_records(run / "results.jsonl");
    const RecordedRun loaded = load_run(run);
    CHECK(loaded.ranked);
    for (const auto& rec : records) {
        if (!rec["predicted_id"].is_number_integer()) continue;
        const int predicted = rec["predicted_id"];
        const auto scene = loaded.scene(rec["scene_id"].get<std::string>());
        const auto f = test::run_cli("figure --results " + q(run) + " --ids " + rec["id"].get<std::string>() +
                                     " --width 300px --dpi 100 -o " + q(dir / "f.png"));
        INFO(f.output);
        CHECK(f.exit_code == 0);
        CHECK_THAT(f.output,
                   Contains("id " + std::to_string(predicted) + " (" + scene->find(predicted)->label + ")"));
        break;
    }
}

TEST_CASE("replay: a run over ../shared/scans with the points' OLT replays with the OLT's objects, not the "
          "scan's (skipped when absent)",
          "[cli][replay][data][scannet]") {
    const fs::path data = test::shared_datasets();
    const fs::path points = data / "scenes" / "scene0000_00";
    const fs::path scans = data.parent_path() / "scans";
    if (!fs::exists(points / "objects.json") || !fs::exists(scans / "scene0000_00"))
        SG_SKIP_TEST("no " << points.string() << " or " << scans.string());
    test::TempDir dir("replay_scans");
    fs::create_directories(dir / "olt");
    fs::copy_file(points / "objects.json", dir / "olt" / "scene0000_00.json");
    const fs::path run = dir / "run";
    const auto r =
        test::run_cli("eval --queries " + q(points / "queries.jsonl") + " --olt " + q(dir / "olt") +
                      " --scenes " + q(scans) + " --render --size 320 --limit 20 --out " + q(run));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto records = sgtest::eval_cli::read_records(run / "results.jsonl");
    REQUIRE(!records.empty());
    CHECK(records[0]["render_mode"] == "mesh"); // the scan's geometry ...
    const RecordedRun loaded = load_run(run);
    const auto scene = loaded.scene("scene0000_00");
    CHECK(scene->objects.size() ==
          read_olt(dir / "olt" / "scene0000_00.json").size()); // ... its OLT's objects
    CHECK(scene->find(2)->label == "table");                   // the scan's own annotation says counter
    CHECK(replay_all(run, records.size()) == records.size());

    const std::string id = records[0]["id"];
    const auto f = test::run_cli("figure --results " + q(run) + " --ids " + id +
                                 " --width 300px --dpi 100 -o " + q(dir / "f.png"));
    INFO(f.output);
    CHECK(f.exit_code == 0);
    if (records[0]["predicted_id"].is_number_integer()) {
        const int p = records[0]["predicted_id"];
        CHECK_THAT(f.output, Contains("id " + std::to_string(p) + " (" + scene->find(p)->label + ")"));
    }
}

TEST_CASE("replay: a VLM run replays from its response cache without a request - --live asks again",
          "[cli][replay][vlm]") {
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        res.set_content(sgtest::completion(sgtest::eval_cli::stand_in_answer(req)), "application/json");
    });
    test::TempDir dir("replay_vlm");
    const fs::path run = shipped_run(
        dir, 2, "--agent vlm --model m --vlm-url " + server.base_url() + " --cache " + q(dir / "cache"));
    const size_t sent = server.count();
    REQUIRE(sent > 0);
    const std::string id = sgtest::eval_cli::read_records(run / "results.jsonl")[0]["id"];

    const auto cached = test::run_cli("replay " + q(run) + " --id " + id + " --cache " + q(dir / "cache") +
                                      " --out " + q(dir / "a"));
    INFO(cached.output);
    CHECK(cached.exit_code == 0);
    CHECK_THAT(cached.output, Contains("response cache") && Contains("replay equals the record"));
    CHECK(server.count() == sent); // not one request

    // A cache without the run's answers: the run's transcript answers, still no request ...
    const auto empty = test::run_cli("replay " + q(run) + " --id " + id + " --cache " + q(dir / "empty") +
                                     " --out " + q(dir / "b"));
    INFO(empty.output);
    CHECK(empty.exit_code == 0);
    CHECK_THAT(empty.output, Contains("answer from: transcript") && Contains("replay equals the record"));
    CHECK(server.count() == sent);
    // ... and without a transcript either, the recorded answer, said so.
    fs::rename(run / "transcript.jsonl", dir / "transcript.jsonl");
    const auto none = test::run_cli("replay " + q(run) + " --id " + id + " --cache " + q(dir / "empty") +
                                    " --out " + q(dir / "b2"));
    INFO(none.output);
    CHECK(none.exit_code == 0);
    CHECK_THAT(none.output, Contains("the cache had no answer"));
    CHECK(server.count() == sent);

    const auto live = test::run_cli("replay " + q(run) + " --id " + id + " --live --out " + q(dir / "c"));
    INFO(live.output);
    CHECK(live.exit_code == 0);
    CHECK(server.count() > sent);
}

TEST_CASE("inspector: a Results case of a run is replayed with the run's settings and scene, its image the "
          "one `replay` draws - a changed setting is said to differ from the run",
          "[gui][replay]") {
    test::TempDir dir("replay_gui");
    const fs::path run = shipped_run(dir, 2);
    const auto records = sgtest::eval_cli::read_records(run / "results.jsonl");
    const std::string id = records[0]["id"];
    const auto cli = test::run_cli("replay " + q(run) + " --id " + id + " --recorded --out " + q(dir / "rp"));
    INFO(cli.output);
    REQUIRE(cli.exit_code == 0);

    ui::AppState app;
    REQUIRE(ui::open_results(app, run));
    REQUIRE(app.results.run);
    int row = -1;
    for (size_t i = 0; i < app.results.rows.size(); ++i)
        if (app.results.rows[i].id == id) row = int(i);
    REQUIRE(row >= 0);
    // The inspector's own settings are the defaults (framed placement, 1000 px): the case must not use them.
    ui::select_case(app, row);
    for (int i = 0; i < 1200 && (ui::busy(app) || app.run_after_load); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        app.now += 0.025;
        ui::poll(app);
    }
    REQUIRE(app.trace);
    CHECK(app.job_error.empty());
    CHECK(app.trace->query.id == id);
    CHECK(app.trace->agent == "replay");
    CHECK(app.form.options.view_options.placement == Placement::Paper);
    const ImageRgb recorded = read_png(dir / "rp" / "prompted.png");
    CHECK(app.trace->prompted_image.width == recorded.width);
    CHECK(app.trace->prompted_image.pixels == recorded.pixels);
    const auto fields = compare_with_record(records[0], *app.trace);
    for (const auto& f : fields) {
        INFO(f.name << ": " << f.recorded << " vs " << f.replayed);
        CHECK((!f.known || f.equal));
    }
    CHECK(ui::settings_differing_from_run(app.form.options, *app.results.run).empty());
    app.form.options.view_options.placement = Placement::Framed;
    CHECK(ui::settings_differing_from_run(app.form.options, *app.results.run) ==
          std::vector<std::string>{"placement"});
}

TEST_CASE("inspector (a real window under xvfb): a run's case shows the recorded view - a changed setting "
          "differs from the run",
          "[gui][replay][xvfb]") {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
        SG_SKIP_TEST("xvfb-run is not installed (apt-get install xvfb xauth)");
    test::TempDir dir("replay_gui_window");
    const fs::path run = shipped_run(dir, 2);
    const auto record = sgtest::eval_cli::read_records(run / "results.jsonl")[0];
    const nlohmann::json script = {
        {"steps",
         {{{"do", "workspace"}, {"name", "results"}},
          {{"do", "open_results"}, {"path", (run / "results.jsonl").string()}, {"work_copy", false}},
          {{"do", "select_case"}, {"index", 0}},
          {{"do", "wait"}, {"frames", 3}},
          {{"do", "views"}, {"n", 2}},
          {{"do", "wait"}, {"frames", 3}}}}};
    test::write_file(dir / "script.json", script.dump());
    const fs::path state = dir / "state.json";
    const std::string cmd = test::gui_child_sanitizer_env() +
                            "timeout 120 xvfb-run -a -s '-screen 0 1400x900x24' " + q(SG_SEEGROUND_EXE) +
                            " gui --timeout 100 --script " + q(dir / "script.json") + " --state-file " +
                            q(state) + " > " + q(dir / "out.txt") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    INFO(sgtest::slurp(dir / "out.txt"));
    REQUIRE(rc == 0);
    const nlohmann::json s = read_json_file(state);
    INFO(s.dump(2));
    CHECK(s["results"]["case_id"] == record["id"]);
    CHECK_THAT(s["results"]["run"].get<std::string>(), Contains("config.json"));
    CHECK(s["trace"]["agent"] == "replay");
    CHECK(s["trace"]["predicted_id"] == record["predicted_id"]);
    CHECK(s["trace"]["markers"] == record["marked"]);
    for (const char* key : {"eye", "target"})
        for (int i = 0; i < 3; ++i)
            CHECK(s["trace"]["camera"][key][i].get<double>() ==
                  Approx(record["camera"][key][i].get<double>()).margin(1e-4));
    CHECK(s["trace"]["camera"]["width"] == record["camera"]["width"]);
    CHECK(s["results"]["settings_differ_from_run"] == nlohmann::json::array({"views"}));
}
