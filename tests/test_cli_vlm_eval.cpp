// `seeground eval --agent vlm` against loopback servers as real ones behave: nothing listening, then a
// server that comes up for --resume; a tolerated error rate; extra body fields; the per-endpoint
// limit; three replicas of which one dies mid-run; Ctrl-C with requests hanging; URLs that are not
// http(s); a key that would go out over plain http.
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <optional>
#include <set>
#include <thread>

using namespace sg;
using namespace sgtest::eval_cli;
using Catch::Matchers::Contains;

namespace {
void answer(const httplib::Request& req, httplib::Response& res) {
    res.set_content(sgtest::completion(stand_in_answer(req)), "application/json");
}

std::string eval_args(const QuerySet& set, const std::string& urls, const std::filesystem::path& out) {
    return "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) +
           " --agent vlm --model test-vl" + urls + " --size 160 --no-cache --out " + quoted(out);
}
} // namespace

TEST_CASE("eval: requests that fail are failures - exit 3 - and --resume runs them again",
          "[cli][eval][vlm][failures]") {
    sgtest::TempDir dir("cli-vlm-failed");
    const QuerySet set = shipped_queries(dir.path(), 6);
    const int port = sgtest::unused_port();
    const std::string url = " --vlm-url http://127.0.0.1:" + std::to_string(port) + "/v1";
    const auto out = dir.path() / "run";
    const std::string base = eval_args(set, url, out) + " --retries 1";

    const auto down = test::run_cli(base);
    INFO(down.output);
    CHECK(down.exit_code == 3);
    CHECK_THAT(down.output, Contains("6 failed") && Contains("--resume"));
    for (const auto& r : read_records(out / "results.jsonl"))
        CHECK(r["failed"] == true);
    const auto s1 = read_json_file(out / "summary.json");
    CHECK(s1["answered"]["failed"] == 6);
    CHECK(s1["answered"]["answered"] == 0);
    CHECK(s1["queries"]["failed"] == 6);
    CHECK_THAT(sgtest::slurp(out / "summary.md"), Contains("Failed queries"));

    sgtest::TestServer server(
        [](const httplib::Request& req, httplib::Response& res, int) { answer(req, res); }, port);
    const auto up = test::run_cli(base + " --resume");
    INFO(up.output);
    CHECK(up.exit_code == 0);
    CHECK_THAT(up.output, Contains("6 queries run, 0 resumed") && Contains("0 failed") &&
                              Contains("(6 failed: they run again)"));
    const auto s2 = read_json_file(out / "summary.json");
    CHECK(s2["queries"]["finished"] == 6);
    CHECK(s2["answered"]["failed"] == 0);
    CHECK(s2["answered"]["answered"] == 6);
    CHECK(s2["accuracy"] == s2["answered"]["accuracy"]);
    // Answered queries are kept on the next resume: nothing is sent.
    const size_t sent = server.count();
    const auto again = test::run_cli(base + " --resume");
    CHECK(again.exit_code == 0);
    CHECK_THAT(again.output, Contains("0 queries run, 6 resumed"));
    CHECK(server.count() == sent);
}

TEST_CASE("eval: --max-error-rate tolerates some failed queries, accuracy shown over all and answered",
          "[cli][eval][vlm][failures]") {
    sgtest::TempDir dir("cli-vlm-rate");
    const QuerySet set = shipped_queries(dir.path(), 5);
    const std::string doomed = nlohmann::json::parse(
        sgtest::slurp(set.queries).substr(0, sgtest::slurp(set.queries).find('\n')))["utterance"];
    sgtest::TestServer server([&](const httplib::Request& req, httplib::Response& res, int) {
        if (req.body.find(doomed) != std::string::npos) {
            res.status = 503;
            res.set_content(R"({"error": {"message": "replica overloaded"}})", "application/json");
            return;
        }
        answer(req, res);
    });
    const std::string urls = " --vlm-url " + server.base_url() + " --retries 1";
    const auto strict = test::run_cli(eval_args(set, urls, dir.path() / "strict"));
    INFO(strict.output);
    CHECK(strict.exit_code == 3);
    CHECK_THAT(strict.output, Contains("over all 5 queries") && Contains("over the 4 answered"));
    const auto summary = read_json_file(dir.path() / "strict" / "summary.json");
    CHECK(summary["answered"]["failed"] == 1);
    CHECK_THAT(summary["errors"].dump(), Contains("replica overloaded"));
    const auto lenient =
        test::run_cli(eval_args(set, urls, dir.path() / "lenient") + " --max-error-rate 25%");
    INFO(lenient.output);
    CHECK(lenient.exit_code == 0);
    CHECK(test::run_cli(eval_args(set, urls, dir.path() / "x") + " --max-error-rate 2").exit_code == 1);
}

TEST_CASE("eval: --extra-body goes into every request and config.json, credentials redacted",
          "[cli][eval][vlm]") {
    sgtest::TestServer server(
        [](const httplib::Request& req, httplib::Response& res, int) { answer(req, res); });
    sgtest::TempDir dir("cli-vlm-extra");
    const QuerySet set = shipped_queries(dir.path(), 2);
    const std::string secret = "sk-SENTINEL-extra-91c2";
    {
        std::ofstream f(dir.path() / "extra.json");
        f << R"({"max_completion_tokens": 700, "chat_template_kwargs": {"enable_thinking": false},
                 "provider_api_key": ")"
          << secret << "\"}";
    }
    const auto out = dir.path() / "run";
    const auto r = test::run_cli(eval_args(set, " --vlm-url " + server.base_url(), out) +
                                 " --max-tokens 0 --temperature none --extra-body @" +
                                 quoted(dir.path() / "extra.json"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(server.count() >= 4);
    for (const auto& got : server.received()) {
        const auto body = got.json();
        CHECK(body["max_completion_tokens"] == 700);
        CHECK(body["chat_template_kwargs"]["enable_thinking"] == false);
        CHECK_FALSE(body.contains("max_tokens"));
        CHECK_FALSE(body.contains("temperature"));
    }
    const auto config = read_json_file(out / "config.json");
    CHECK(config["vlm"]["extra_body"]["max_completion_tokens"] == 700);
    CHECK(config["vlm"]["extra_body"]["provider_api_key"] == "[redacted]");
    CHECK(config["vlm"]["temperature"].is_null());
    CHECK(sgtest::slurp(out / "config.json").find(secret) == std::string::npos);

    const auto inline_json =
        test::run_cli(eval_args(set, " --vlm-url " + server.base_url(), dir.path() / "b") +
                      " --extra-body '{\"top_p\": 0.25}'");
    INFO(inline_json.output);
    CHECK(inline_json.exit_code == 0);
    CHECK(server.received().back().json()["top_p"] == 0.25);
    const auto bad = test::run_cli(eval_args(set, " --vlm-url " + server.base_url(), dir.path() / "c") +
                                   " --extra-body '[1, 2]'");
    CHECK(bad.exit_code == 1);
    CHECK_THAT(bad.output, Contains("--extra-body") && Contains("object"));
}

TEST_CASE("eval: --endpoint-limit bounds the requests in flight to the endpoint", "[cli][eval][vlm]") {
    // The regression of #18: the limit was stored under the base URL and looked up under the endpoint.
    sgtest::TestServer* self = nullptr;
    sgtest::TestServer server([&](const httplib::Request& req, httplib::Response& res, int) {
        self->wait(std::chrono::milliseconds(60));
        answer(req, res);
    });
    self = &server;
    sgtest::TempDir dir("cli-vlm-limit");
    const QuerySet set = shipped_queries(dir.path(), 16);
    const auto r = test::run_cli(eval_args(set, " --vlm-url " + server.base_url(), dir.path() / "run") +
                                 " --jobs 8 --endpoint-limit 2");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(server.max_in_flight() == 2);
}

TEST_CASE("eval: three replicas, one dies mid-run - every query answered, none twice",
          "[cli][eval][vlm][endpoints]") {
    std::vector<std::unique_ptr<sgtest::TestServer>> servers(3);
    // Handlers reach their server through a pointer that stays set while it shuts down (reset() clears
    // the unique_ptr before the destructor waits for the handlers in flight).
    std::vector<sgtest::TestServer*> self(3, nullptr);
    for (size_t i = 0; i < servers.size(); ++i) {
        servers[i] = std::make_unique<sgtest::TestServer>(
            [&self, i](const httplib::Request& req, httplib::Response& res, int) {
                self[i]->wait(std::chrono::milliseconds(40));
                answer(req, res);
            });
        self[i] = servers[i].get();
    }
    std::string urls;
    for (const auto& s : servers)
        urls += " --vlm-url " + s->base_url();
    const std::string dying = servers[1]->base_url() + "/chat/completions";
    std::atomic<bool> done{false};
    size_t served_before_death = 0;
    std::thread killer([&] {
        while (!done && servers[1]->count() < 12)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        served_before_death = servers[1]->count();
        servers[1].reset(); // stops listening; requests in flight there are cut off
    });
    sgtest::TempDir dir("cli-vlm-replicas");
    const QuerySet set = shipped_queries(dir.path(), 48);
    const auto out = dir.path() / "run";
    const auto r = test::run_cli(eval_args(set, urls, out) + " --jobs 6 --endpoint-limit 2 --retries 3");
    done = true;
    killer.join();
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(served_before_death >= 12);
    const auto records = read_records(out / "results.jsonl");
    CHECK(records.size() == set.count); // no query twice
    std::set<std::string> ids;
    for (const auto& rec : records) {
        ids.insert(rec["id"].get<std::string>());
        CHECK(rec["failed"] == false);
        CHECK_FALSE(rec["predicted_id"].is_null());
    }
    CHECK(ids.size() == set.count);
    const auto summary = read_json_file(out / "summary.json");
    const auto& endpoints = summary["endpoints"];
    INFO(endpoints.dump(1));
    REQUIRE(endpoints.size() == 3);
    CHECK(endpoints[dying]["errors"].get<int>() >= 1);
    // Rested after its failures: a few probes at most, not a share of every request that followed.
    CHECK(endpoints[dying]["attempts"].get<int>() <= int(served_before_death) + 8);
    for (const auto& s : {servers[0].get(), servers[2].get()})
        CHECK(s->max_in_flight() <= 2);
    CHECK_THAT(sgtest::slurp(out / "summary.md"), Contains("## Endpoints") && Contains(dying));
}

TEST_CASE("eval: Ctrl-C aborts hanging requests at once - their queries are failed records",
          "[cli][eval][vlm]") {
    sgtest::TestServer* self = nullptr;
    sgtest::TestServer server([&](const httplib::Request& req, httplib::Response& res, int) {
        self->wait(std::chrono::seconds(30));
        answer(req, res);
    });
    self = &server;
    sgtest::TempDir dir("cli-vlm-int");
    const QuerySet set = shipped_queries(dir.path(), 4);
    const auto out = dir.path() / "run";
    const pid_t pid = spawn({SG_SEEGROUND_EXE,
                             "eval",
                             "--queries",
                             set.queries.string(),
                             "--olt",
                             set.olt.string(),
                             "--agent",
                             "vlm",
                             "--model",
                             "test-vl",
                             "--vlm-url",
                             server.base_url(),
                             "--size",
                             "160",
                             "--no-cache",
                             "--jobs",
                             "2",
                             "--timeout",
                             "60",
                             "--out",
                             out.string()});
    REQUIRE(pid > 0);
    for (int i = 0; i < 2000 && server.count() < 2; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    REQUIRE(server.count() >= 2);
    const auto t0 = std::chrono::steady_clock::now();
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(s < 5.0); // not the 60 s timeout, nor retries after it
    const auto records = read_records(out / "results.jsonl");
    for (const auto& r : records) {
        CHECK(r["failed"] == true);
        CHECK_THAT(r["error"].get<std::string>(), Contains("cancelled"));
    }
}

TEST_CASE("vlm commands accept http and https URLs only and keep keys off plain http",
          "[cli][vlm][secrets]") {
    const std::string scene = (kScenes / "synth_living_01").string();
    sgtest::TempDir dir("cli-vlm-url");
    const auto file_url = test::run_cli("ground " + scene +
                                        " \"the sofa\" --agent vlm --model m --no-cache "
                                        "--vlm-url 'file:///etc/hostname?' --out " +
                                        quoted(dir.path() / "a"));
    INFO(file_url.output);
    CHECK(file_url.exit_code == 1);
    CHECK_THAT(file_url.output, Contains("http:// or https://"));

    const std::string key = "sk-SENTINEL-http-5d1e";
    const auto t0 = std::chrono::steady_clock::now();
    const auto insecure =
        test::run_cli_env("SEEGROUND_API_KEY=" + key,
                          "vlm-check --vlm-url http://192.0.2.10:8000/v1 --model m --size 160 --out " +
                              quoted(dir.path() / "b"));
    INFO(insecure.output);
    CHECK(insecure.exit_code == 1);
    CHECK_THAT(insecure.output, Contains("--allow-insecure-key"));
    CHECK(insecure.output.find(key) == std::string::npos);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5)); // refused before connecting

    // Only OPENAI_API_KEY set, a plain-http local server: it never sees that key.
    sgtest::TestServer server(
        [](const httplib::Request& req, httplib::Response& res, int) { answer(req, res); });
    const auto local = test::run_cli_env("OPENAI_API_KEY=" + key, "vlm-check --vlm-url " + server.base_url() +
                                                                      " --model m --size 160 --out " +
                                                                      quoted(dir.path() / "c"));
    INFO(local.output);
    REQUIRE(server.count() >= 1);
    for (const auto& got : server.received())
        CHECK(got.headers.count("Authorization") == 0);
}
