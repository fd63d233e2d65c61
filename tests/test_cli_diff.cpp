// `seeground diff RUN_A RUN_B` over two real evaluations with different settings: the 2x2 table agrees
// with both summaries, hits(B) - hits(A) = (wrong->right) - (right->wrong), every split's counts are the
// summaries', and the configuration fields that differ are named.
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "test_skip.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

namespace {
nlohmann::json diff_json(const std::filesystem::path& a, const std::filesystem::path& b,
                         const std::string& extra = "") {
    const auto r = test::run_cli("diff " + quoted(a) + " " + quoted(b) + " --json" + extra);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    // stderr comes along: a warning line may precede the object, the only line that starts with '{'
    const size_t start = r.output.front() == '{' ? 0 : r.output.find("\n{") + 1;
    return nlohmann::json::parse(r.output.substr(start));
}

// The summary's split {total, hits} at a path of its "accuracy".
nlohmann::json summary_split(const nlohmann::json& summary, const std::vector<std::string>& path) {
    nlohmann::json j = summary["accuracy"];
    for (const auto& k : path)
        j = j.value(k, nlohmann::json::object());
    return j;
}

// The identity and the table against both runs' own records and summaries.
void check_diff(const nlohmann::json& d, const std::filesystem::path& a, const std::filesystem::path& b,
                const std::vector<std::string>& headline) {
    const auto& t = d["table"];
    const int rr = t["right_right"], rw = t["right_wrong"], wr = t["wrong_right"], ww = t["wrong_wrong"];
    const auto sa = read_json_file(a / "summary.json"), sb = read_json_file(b / "summary.json");
    const auto ha = summary_split(sa, headline), hb = summary_split(sb, headline);
    CHECK(d["queries"]["common"] == ha["total"]);
    CHECK(rr + rw + wr + ww == ha["total"].get<int>());
    CHECK(rr + rw == ha["hits"].get<int>()); // hits(A), as A's summary counts them
    CHECK(rr + wr == hb["hits"].get<int>());
    CHECK(d["hits"]["b"].get<int>() - d["hits"]["a"].get<int>() == wr - rw);
    CHECK(d["flipped"].size() == size_t(wr + rw));
    // Each flipped case is right in one run's records and wrong in the other's.
    std::map<std::string, bool> right_a, right_b;
    for (const auto& r : read_records(a / "results.jsonl"))
        right_a[r["id"]] = r["correct"];
    for (const auto& r : read_records(b / "results.jsonl"))
        right_b[r["id"]] = r["correct"];
    for (const auto& f : d["flipped"]) {
        const bool to_right = f["flip"] == "wrong_to_right";
        CHECK(right_a.at(f["id"]) == !to_right);
        CHECK(right_b.at(f["id"]) == to_right);
        CHECK(f["failure_a"].is_string());
    }
}
} // namespace

TEST_CASE("diff: two offline runs with other scoring parameters - table, identity, flipped, config",
          "[cli][diff]") {
    sgtest::TempDir dir("cli-diff");
    const QuerySet set = shipped_queries(dir.path(), 0);
    const auto options = dir.path() / "weak_labels.json";
    std::ofstream(options) << R"({"label_weight": 0.0})"; // labels no longer pick: some answers flip
    const std::string eval = "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt);
    REQUIRE(test::run_cli(eval + " --out " + quoted(dir.path() / "a")).exit_code == 0);
    REQUIRE(test::run_cli(eval + " --agent-options " + quoted(options) + " --out " + quoted(dir.path() / "b"))
                .exit_code == 0);
    const auto a = dir.path() / "a", b = dir.path() / "b";

    const auto d = diff_json(a, b);
    check_diff(d, a, b, {"other", "overall"});
    CHECK(d["queries"]["common"] == set.count);
    CHECK(!d["flipped"].empty()); // the settings changed answers: the identity is not 0 = 0
    REQUIRE(d["splits"].size() == 1);
    CHECK(d["splits"][0]["name"] == "other (by id)");
    CHECK(d["unexpected_config_fields"].dump() == R"(["agent_options.label_weight"])");
    CHECK(diff_json(a, b, " --expect agent_options")["unexpected_config_fields"].empty());

    check_diff(diff_json(b, a), b, a, {"other", "overall"}); // the other way round: the flips reverse
    const auto text = test::run_cli("diff " + quoted(b) + " " + quoted(a) + " --flipped 1");
    INFO(text.output);
    CHECK(text.exit_code == 0);
    CHECK_THAT(text.output,
               Contains("A right") && Contains("B wrong") && Contains("wrong->right") &&
                   Contains("agent_options.label_weight: A 0.0, B null") &&
                   Contains("warning: the runs differ in more than the fields named by --expect") &&
                   Contains("more (--flipped 0 lists all)"));
    // figure --against: the first flipped cases, each with its answer in A and in B.
    const auto fig =
        test::run_cli("figure --results " + quoted(a) + " --against " + quoted(b) +
                      " --flipped 2 --width 320px --dpi 40 -o " + quoted(dir.path() / "flip.png"));
    INFO(fig.output);
    REQUIRE(fig.exit_code == 0);
    for (size_t i = 0; i < 2 && i < d["flipped"].size(); ++i) {
        const auto& f = d["flipped"][i];
        const bool to_right = f["flip"] == "wrong_to_right";
        const std::string id = f["id"];
        for (const auto& [tag, right] : {std::pair{" A ", !to_right}, std::pair{" B ", to_right}}) {
            const auto at = fig.output.find(id + tag);
            REQUIRE(at != std::string::npos);
            const std::string line = fig.output.substr(at, fig.output.find('\n', at) - at);
            CHECK_THAT(line, Contains(right ? "  correct" : "  wrong"));
        }
    }
    CHECK(std::filesystem::exists(dir.path() / "flip.png"));

    const auto same = test::run_cli("diff " + quoted(a) + " " + quoted(a));
    CHECK(same.exit_code == 0);
    CHECK_THAT(same.output,
               Contains("config: the same settings") && Contains("hits: A") && !Contains("flipped ("));
}

TEST_CASE("diff: a missing folder, a malformed record or config is exit 2 naming the file and line",
          "[cli][diff]") {
    sgtest::TempDir dir("cli-diff-bad");
    const QuerySet set = shipped_queries(dir.path(), 3);
    const auto a = dir.path() / "a";
    REQUIRE(test::run_cli("eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) + " --out " +
                          quoted(a))
                .exit_code == 0);
    auto r = test::run_cli("diff " + quoted(a) + " " + quoted(dir.path() / "nope"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains("nope") && Contains("no such folder"));
    r = test::run_cli("diff " + quoted(a));
    CHECK(r.exit_code == 2);

    const auto b = dir.path() / "b";
    std::filesystem::copy(a, b, std::filesystem::copy_options::recursive);
    const std::string lines = sgtest::slurp(b / "results.jsonl");
    std::ofstream(b / "results.jsonl") << lines.substr(0, lines.find('\n') + 1) << "{\"broken\n"
                                       << lines.substr(lines.find('\n') + 1);
    r = test::run_cli("diff " + quoted(a) + " " + quoted(b));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains("results.jsonl:2") && Contains("not a result record"));

    std::ofstream(b / "results.jsonl") << lines;
    std::ofstream(b / "config.json") << "{\"agent\": ";
    r = test::run_cli("diff " + quoted(a) + " " + quoted(b));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains("config.json"));
}

TEST_CASE("diff: Nr3D and ScanRefer runs on ground-truth and predicted boxes, every split as summarized",
          "[cli][diff][datasets]") {
    const auto data = test::shared_datasets();
    if (!std::filesystem::exists(data / "queries" / "nr3d_val_dev.jsonl")) SG_SKIP_TEST("no shared datasets");
    sgtest::TempDir dir("cli-diff-data");
    struct Case {
        std::string dataset;
        std::vector<std::pair<std::vector<std::string>, std::string>> splits; // summary path, diff name
    };
    const std::vector<Case> cases = {
        {"nr3d",
         {{{"nr3d", "overall"}, "Nr3D overall"},
          {{"nr3d", "easy"}, "Nr3D easy"},
          {{"nr3d", "hard"}, "Nr3D hard"},
          {{"nr3d", "view_dep"}, "Nr3D view-dep"},
          {{"nr3d", "view_indep"}, "Nr3D view-indep"}}},
        {"scanrefer",
         {{{"scanrefer", "acc25", "overall"}, "ScanRefer overall @0.25"},
          {{"scanrefer", "acc25", "unique"}, "ScanRefer unique @0.25"},
          {{"scanrefer", "acc25", "multiple"}, "ScanRefer multiple @0.25"},
          {{"scanrefer", "acc50", "unique"}, "ScanRefer unique @0.5"},
          {{"scanrefer", "acc50", "multiple"}, "ScanRefer multiple @0.5"}}},
    };
    for (const auto& c : cases) {
        const auto olt = data / "olt" / c.dataset;
        const std::string eval = "eval --queries " +
                                 quoted(data / "queries" / (c.dataset + "_val_dev.jsonl")) + " --gt-olt " +
                                 quoted(olt / "gt") + " --limit 80";
        const auto a = dir.path() / (c.dataset + "_gt"), b = dir.path() / (c.dataset + "_pred");
        REQUIRE(test::run_cli(eval + " --olt " + quoted(olt / "gt") + " --out " + quoted(a)).exit_code == 0);
        REQUIRE(test::run_cli(eval + " --olt " + quoted(olt / "pred") + " --out " + quoted(b)).exit_code ==
                0);
        const auto d = diff_json(a, b, " --expect olt,olt_name");
        check_diff(d, a, b, c.splits.front().first);
        CHECK(d["unexpected_config_fields"].empty());
        const auto sa = read_json_file(a / "summary.json"), sb = read_json_file(b / "summary.json");
        for (const auto& [path, name] : c.splits) {
            INFO(c.dataset << " " << name);
            nlohmann::json got;
            for (const auto& s : d["splits"])
                if (s["name"] == name) got = s;
            REQUIRE(got.is_object());
            CHECK(got["a"]["hits"] == summary_split(sa, path)["hits"]);
            CHECK(got["a"]["total"] == summary_split(sa, path)["total"]);
            CHECK(got["b"]["hits"] == summary_split(sb, path)["hits"]);
            CHECK(got["b"]["total"] == summary_split(sb, path)["total"]);
        }
    }
}
