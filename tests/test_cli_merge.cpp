// `eval --shard K/N` and `seeground merge`: three shards of a VLM run against a loopback server, merged,
// report the same summary.json as one unsplit run, timings aside; broken part sets are refused.
#include "cli_runner.h"
#include "eval/runner.h"
#include "eval_cli_fixture.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

namespace {
// The summary without what depends on the clock.
nlohmann::json without_timings(nlohmann::json j) {
    static const std::set<std::string> timing = {
        "wall_s",           "mean_times_ms",          "mean_query_ms",
        "latency_ms_total", "latency_ms_per_request", "latency_ms_mean"};
    if (j.is_object()) {
        nlohmann::json out = nlohmann::json::object();
        for (auto& [k, v] : j.items())
            if (!timing.count(k)) out[k] = without_timings(v);
        return out;
    }
    if (j.is_array())
        for (auto& v : j)
            v = without_timings(v);
    return j;
}
} // namespace

TEST_CASE("shards: the parts are disjoint, cover every query and keep its order", "[eval][shard]") {
    std::vector<LabeledQuery> qs(10);
    for (size_t i = 0; i < qs.size(); ++i)
        qs[i].text.id = std::to_string(i) + "q"; // "q" + ... trips GCC 12's -Wrestrict
    std::vector<std::string> joined;
    for (int k = 1; k <= 3; ++k)
        for (const auto& q : shard_of(qs, parse_shard(std::to_string(k) + "/3")))
            joined.push_back(q.text.id);
    REQUIRE(joined.size() == qs.size());
    for (size_t i = 0; i < qs.size(); ++i)
        CHECK(joined[i] == qs[i].text.id);
    CHECK(shard_of(qs, parse_shard("7/7")).size() == 2);
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x"})
        CHECK_THROWS_WITH(parse_shard(bad), Contains("--shard"));
}

TEST_CASE("merge: three shards give the summary of one unsplit run", "[cli][eval][vlm][shard]") {
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        res.set_content(sgtest::completion(stand_in_answer(req)), "application/json");
    });
    sgtest::TempDir dir("cli-merge");
    const QuerySet set = shipped_queries(dir.path(), 40); // two scenes: the shards split one of them
    const std::string base = "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) +
                             " --agent vlm --model test-vl --vlm-url " + server.base_url() +
                             " --size 160 --no-cache --jobs 3 --limit 31";
    const auto whole = test::run_cli(base + " --out " + quoted(dir.path() / "whole"));
    INFO(whole.output);
    REQUIRE(whole.exit_code == 0);
    std::string parts;
    for (int k = 1; k <= 3; ++k) {
        const auto part = dir.path() / ("part" + std::to_string(k));
        const auto r = test::run_cli(base + " --shard " + std::to_string(k) + "/3 --out " + quoted(part));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        CHECK(read_json_file(part / "config.json")["shard"] == std::to_string(k) + "/3");
        parts += ' ';
        parts += quoted(part);
    }
    // Given out of order: the shard numbers decide the order.
    const auto merged =
        test::run_cli("merge " + quoted(dir.path() / "merged") + " " + quoted(dir.path() / "part3") + " " +
                      quoted(dir.path() / "part1") + " " + quoted(dir.path() / "part2"));
    INFO(merged.output);
    REQUIRE(merged.exit_code == 0);
    CHECK_THAT(merged.output, Contains("3 parts, 31 queries"));
    const auto a = read_json_file(dir.path() / "whole" / "summary.json");
    const auto b = read_json_file(dir.path() / "merged" / "summary.json");
    CHECK(a["queries"]["total"] == 31);
    CHECK(without_timings(a).dump(1) == without_timings(b).dump(1));
    std::map<std::string, nlohmann::json> ra, rb; // results.jsonl is in the order queries finished
    for (const auto& r : read_records(dir.path() / "whole" / "results.jsonl"))
        ra[r["id"].get<std::string>()] = r;
    for (const auto& r : read_records(dir.path() / "merged" / "results.jsonl"))
        rb[r["id"].get<std::string>()] = r;
    REQUIRE(ra.size() == 31);
    REQUIRE(rb.size() == 31);
    for (const auto& [id, r] : ra) {
        INFO(id);
        CHECK(rb.at(id)["predicted_id"] == r["predicted_id"]);
    }
    CHECK(read_records(dir.path() / "merged" / "transcript.jsonl").size() ==
          read_records(dir.path() / "whole" / "transcript.jsonl").size());

    const auto missing = test::run_cli("merge " + quoted(dir.path() / "m2") + " " +
                                       quoted(dir.path() / "part1") + " " + quoted(dir.path() / "part3"));
    CHECK(missing.exit_code == 1);
    CHECK_THAT(missing.output, Contains("missing shard(s) 2/3"));
    const auto twice =
        test::run_cli("merge " + quoted(dir.path() / "m3") + parts + " " + quoted(dir.path() / "part2"));
    CHECK(twice.exit_code == 1);
    CHECK_THAT(twice.output, Contains("given twice"));
    const auto into_existing = test::run_cli("merge " + quoted(dir.path() / "merged") + parts);
    CHECK(into_existing.exit_code == 1);
    CHECK_THAT(into_existing.output, Contains("already holds results"));
    const auto other = test::run_cli(base + " --shard 1/2 --seed 5 --out " + quoted(dir.path() / "other"));
    REQUIRE(other.exit_code == 0);
    const auto mixed = test::run_cli("merge " + quoted(dir.path() / "m4") + " " +
                                     quoted(dir.path() / "part1") + " " + quoted(dir.path() / "other"));
    CHECK(mixed.exit_code == 1);
}
