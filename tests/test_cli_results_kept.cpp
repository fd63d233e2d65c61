// No result lost or mixed: a refused eval changes nothing in its folder; --resume and merge compare the
// experiment field by field (naming the field) and not the deployment (the server's URL); merge takes
// the run lock and refuses a part stopped early; a run where nothing answers stops early, its finished
// records kept.
#include "cli_runner.h"
#include "eval/run_config.h"
#include "eval_cli_fixture.h"
#include "util/folder_lock.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

namespace {
void answer(const httplib::Request& req, httplib::Response& res) {
    res.set_content(sgtest::completion(stand_in_answer(req)), "application/json");
}

std::string offline_eval(const QuerySet& set, const std::filesystem::path& out) {
    return "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) + " --out " + quoted(out);
}

std::string vlm_eval(const QuerySet& set, const std::string& url, const std::filesystem::path& out) {
    return "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) +
           " --agent vlm --model test-vl --vlm-url " + url + " --size 160 --no-cache --out " + quoted(out);
}

// Every file of the folder with its bytes, to see that nothing changed.
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() != FolderLock::kFileName)
            out[std::filesystem::relative(e.path(), dir).string()] = sgtest::slurp(e.path());
    return out;
}
} // namespace

TEST_CASE("results kept: the comparison names the field and leaves the deployment out", "[eval][resume]") {
    const auto a = nlohmann::json::parse(R"({"agent": "vlm", "vlm": {"base_url": "http://a/v1", "model": "m",
        "extra_body": {"top_p": 0.5}}, "options": {"views": 1}})");
    auto b = a;
    b["vlm"]["base_url"] = "http://b/v1";
    CHECK(config_differences(a, b).empty());
    b["vlm"]["model"] = "other";
    b["vlm"]["extra_body"]["top_p"] = 0.9;
    b["options"]["views"] = 2;
    b["limit"] = 3;
    CHECK(config_differences(a, b) ==
          std::vector<std::string>{"options.views", "vlm.extra_body.top_p", "vlm.model", "limit"});
    CHECK(join_fields(config_differences(a, b)) == "options.views, vlm.extra_body.top_p, vlm.model, limit");
}

TEST_CASE("results kept: a refused eval changes nothing, and a later --resume still sees the old settings",
          "[cli][eval][resume]") {
    sgtest::TempDir dir("kept-refused");
    const QuerySet set = shipped_queries(dir.path(), 4);
    const auto out = dir.path() / "run";
    const auto first = test::run_cli(offline_eval(set, out));
    INFO(first.output);
    REQUIRE(first.exit_code == 0);
    const auto before = snapshot(out);

    const auto refused = test::run_cli(offline_eval(set, out) + " --view bev");
    INFO(refused.output);
    CHECK(refused.exit_code == 1);
    CHECK_THAT(refused.output, Contains("already holds results"));
    CHECK(snapshot(out) == before);

    // The old run's settings are still what a resume is held to.
    const auto resumed = test::run_cli(offline_eval(set, out) + " --view bev --resume");
    INFO(resumed.output);
    CHECK(resumed.exit_code == 1);
    CHECK_THAT(resumed.output, Contains("different configuration") && Contains("options.view"));
    CHECK(snapshot(out) == before);
}

TEST_CASE("results kept: --resume on another server resumes - another model is refused by name",
          "[cli][eval][vlm][resume]") {
    sgtest::TestServer first(
        [](const httplib::Request& req, httplib::Response& res, int) { answer(req, res); });
    sgtest::TestServer moved(
        [](const httplib::Request& req, httplib::Response& res, int) { answer(req, res); });
    sgtest::TempDir dir("kept-moved");
    const QuerySet set = shipped_queries(dir.path(), 4);
    const auto out = dir.path() / "run";
    const auto r = test::run_cli(vlm_eval(set, first.base_url(), out) + " --limit 2");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    // The limit is the experiment; the server's URL is not.
    const auto other_limit = test::run_cli(vlm_eval(set, moved.base_url(), out) + " --resume");
    CHECK(other_limit.exit_code == 1);
    CHECK_THAT(other_limit.output, Contains("(limit)"));
    const auto same = test::run_cli(vlm_eval(set, moved.base_url(), out) + " --limit 2 --resume");
    INFO(same.output);
    CHECK(same.exit_code == 0);
    CHECK_THAT(same.output, Contains("0 queries run, 2 resumed"));
    const std::string other_model = vlm_eval(set, moved.base_url(), out) + " --limit 2 --resume";
    const auto refused =
        test::run_cli(other_model.substr(0, other_model.find("--model test-vl")) + "--model other-vl" +
                      other_model.substr(other_model.find("--model test-vl") + 15));
    INFO(refused.output);
    CHECK(refused.exit_code == 1);
    CHECK_THAT(refused.output, Contains("different configuration") && Contains("vlm.model"));
}

TEST_CASE("results kept: merge takes the run lock and refuses a part stopped early", "[cli][eval][shard]") {
    sgtest::TempDir dir("kept-merge");
    const QuerySet set = shipped_queries(dir.path(), 4);
    std::string parts;
    for (int k = 1; k <= 2; ++k) {
        const auto part = dir.path() / ("part" + std::to_string(k));
        const auto r = test::run_cli(offline_eval(set, part) + " --shard " + std::to_string(k) + "/2");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        parts += ' ';
        parts += quoted(part);
    }
    const auto merged = dir.path() / "merged";
    {
        const FolderLock running(merged); // as an eval running there holds it
        const auto r = test::run_cli("merge " + quoted(merged) + parts);
        INFO(r.output);
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.output, Contains("in use by another seeground run"));
        CHECK_FALSE(std::filesystem::exists(merged / "results.jsonl"));
    }
    {
        const FolderLock running(dir.path() / "part2"); // a part being resumed
        CHECK(test::run_cli("merge " + quoted(merged) + parts).exit_code == 1);
    }
    // What Ctrl-C leaves: a summary of the queries that finished, marked stopped.
    const auto summary_path = dir.path() / "part2" / "summary.json";
    const std::string finished = sgtest::slurp(summary_path);
    auto summary = nlohmann::json::parse(finished);
    summary["stopped"] = true;
    { std::ofstream(summary_path) << summary.dump(2); }
    const auto stopped = test::run_cli("merge " + quoted(merged) + parts);
    INFO(stopped.output);
    CHECK(stopped.exit_code == 1);
    CHECK_THAT(stopped.output,
               Contains("part2") && Contains("stopped before it finished") && Contains("--resume"));
    { std::ofstream(summary_path) << finished; }
    const auto ok = test::run_cli("merge " + quoted(merged) + parts);
    INFO(ok.output);
    CHECK(ok.exit_code == 0);
}

TEST_CASE("results kept: a run where nothing answers stops after --max-consecutive-failures",
          "[cli][eval][vlm][failures]") {
    sgtest::TempDir dir("kept-give-up");
    const QuerySet set = shipped_queries(dir.path(), 12);
    const std::string dead = "http://127.0.0.1:" + std::to_string(sgtest::unused_port()) + "/v1";
    const auto out = dir.path() / "run";
    const auto r = test::run_cli(vlm_eval(set, dead, out) + " --retries 1 --max-consecutive-failures 3");
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output,
               Contains("stopped early") && Contains("3 queries in a row failed") && Contains("--resume"));
    const auto records = read_records(out / "results.jsonl");
    CHECK(records.size() >= 3);
    CHECK(records.size() < set.count);
    for (const auto& rec : records)
        CHECK(rec["failed"] == true);
    CHECK(read_json_file(out / "summary.json")["stopped"] == true);

    // A count, not a guess: a negative one is refused.
    CHECK(test::run_cli(vlm_eval(set, dead, dir.path() / "x") + " --max-consecutive-failures -1").exit_code ==
          1);
}
