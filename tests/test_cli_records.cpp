// One record per query, end to end: a run against a flaky stand-in server, then --resume with the
// server well; results.jsonl holds one line per query, the failed tries are in attempts.jsonl, and
// `figure --results --wrong` draws exactly the cases the summary counts as wrong.
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <set>
#include <sstream>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

TEST_CASE("eval: after a flaky server and --resume, one line per query - figure --wrong draws the summary's "
          "wrong cases",
          "[cli][eval][vlm][records]") {
    sgtest::TempDir dir("cli-records");
    const QuerySet set = shipped_queries(dir.path(), 8);
    std::vector<std::string> doomed; // every other query's choose request fails while the server is flaky
    const auto queries = read_records(set.queries);
    for (size_t i = 0; i < queries.size(); i += 2)
        doomed.push_back(queries[i]["utterance"]);
    std::atomic<bool> flaky{true};
    sgtest::TestServer server([&](const httplib::Request& req, httplib::Response& res, int) {
        const bool choose = req.body.find("image_url") != std::string::npos;
        for (const auto& u : doomed)
            if (flaky && choose && req.body.find(u) != std::string::npos) {
                res.status = 503;
                res.set_content(R"({"error": {"message": "replica overloaded"}})", "application/json");
                return;
            }
        res.set_content(sgtest::completion(stand_in_answer(req)), "application/json");
    });
    const auto out = dir.path() / "run";
    const std::string eval = "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) +
                             " --agent vlm --model test-vl --vlm-url " + server.base_url() +
                             " --size 160 --no-cache --retries 1 --out " + quoted(out);
    const auto first = test::run_cli(eval);
    INFO(first.output);
    REQUIRE(first.exit_code == 3);
    size_t failed = 0;
    for (const auto& r : read_records(out / "results.jsonl"))
        failed += r["failed"] == true;
    REQUIRE(failed == doomed.size());

    flaky = false;
    for (int pass = 0; pass < 2; ++pass) { // the second resume runs nothing and must change nothing
        const auto resumed = test::run_cli(eval + " --resume");
        INFO(resumed.output);
        REQUIRE(resumed.exit_code == 0);
        const auto lines = read_records(out / "results.jsonl"); // every line, as pandas or jq reads it
        CHECK(lines.size() == set.count);
        std::set<std::string> ids;
        for (const auto& r : lines) {
            ids.insert(r["id"].get<std::string>());
            CHECK(r["failed"] == false);
        }
        CHECK(ids.size() == set.count);
        const auto attempts = read_records(out / "attempts.jsonl");
        CHECK(attempts.size() == failed);
        for (const auto& r : attempts)
            CHECK(r["failed"] == true);
    }

    const auto summary = read_json_file(out / "summary.json");
    const auto& overall = summary["accuracy"]["other"]["overall"];
    const int wrong_in_summary = overall["total"].get<int>() - overall["hits"].get<int>();
    std::set<std::string> wrong_ids;
    for (const auto& r : read_records(out / "results.jsonl"))
        if (r["correct"] == false) wrong_ids.insert(r["id"].get<std::string>());
    REQUIRE(int(wrong_ids.size()) == wrong_in_summary);
    REQUIRE(wrong_in_summary > 0);

    const auto fig =
        test::run_cli("figure --results " + quoted(out) + " --wrong 100 --width 320px --dpi 40 -o " +
                      quoted(dir.path() / "wrong.png"));
    INFO(fig.output);
    REQUIRE(fig.exit_code == 0);
    std::set<std::string> drawn;
    std::istringstream lines(fig.output);
    for (std::string line; std::getline(lines, line);) {
        const std::string first_word = line.substr(0, line.find(' '));
        if (wrong_ids.count(first_word) || first_word.rfind("synth_", 0) == 0) {
            drawn.insert(first_word);
            CHECK_THAT(line, Contains("wrong"));
            CHECK_THAT(line, !Contains("no answer"));
        }
    }
    CHECK(drawn == wrong_ids);
}
