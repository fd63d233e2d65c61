// The API key, end to end: every command that can talk to a model runs against a local server that echoes
// the key back in every field it controls (answer text, model name, finish reason, error messages), and
// afterwards the key may appear nowhere: not in stdout or stderr, not in any file under the output
// folders, the response cache or the default cache under HOME.
#include "cli_runner.h"
#include "scene_test_files.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace sg;

namespace {
const std::string kKey = "sk-SENTINEL-cli-7b3e0d-do-not-leak";

std::string shipped_scene() {
    return (std::filesystem::path(SG_SOURCE_DIR) / "data" / "scenes" / "synth_living_01").string();
}

// A completion whose every free-text field carries whatever Authorization header came in.
std::string echoing_completion(const std::string& answer, const std::string& echoed) {
    return nlohmann::json{
        {"id", "cmpl-" + echoed},
        {"model", "model-" + echoed},
        {"choices",
         {{{"index", 0},
           {"message", {{"role", "assistant"}, {"content", answer + " (you sent " + echoed + ")"}}},
           {"finish_reason", "stop " + echoed}}}},
        {"usage", {{"prompt_tokens", 5}, {"completion_tokens", 3}, {"total_tokens", 8}}}}
        .dump();
}

struct Run {
    std::string what;
    test::CliResult result;
};
} // namespace

TEST_CASE("secrets: no VLM command leaks the API key to output, artifacts or caches", "[cli][vlm][secrets]") {
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        const std::string auth = req.get_header_value("Authorization");
        const bool choose = req.body.find("image_url") != std::string::npos;
        res.set_content(echoing_completion(
                            choose ? "Predicted ID: 3" : R"({"Target": "sofa", "Anchor": "window"})", auth),
                        "application/json");
    });
    // Fails every request, quoting the key the way real servers do in their 401 messages.
    sgtest::TestServer refusing([](const httplib::Request& req, httplib::Response& res, int) {
        res.status = 401;
        res.set_content(R"({"error": {"message": "Incorrect API key provided: )" +
                            req.get_header_value("Authorization") + R"("}})",
                        "application/json");
    });
    test::TempDir dir("cli_secrets");
    // HOME and XDG_CACHE_HOME inside the scanned folder: the default cache is searched too.
    const std::string env = "SEEGROUND_API_KEY=" + kKey + " HOME=" + (dir / "home").string() +
                            " XDG_CACHE_HOME=" + (dir / "xdg").string();
    const std::string vlm = " --vlm-url " + server.base_url() + " --model test-vl --size 200";
    const std::string scene = shipped_scene();

    std::vector<Run> runs;
    auto cli = [&](const std::string& what, const std::string& args) {
        runs.push_back({what, test::run_cli_env(env, args)});
        return runs.back().result;
    };
    const std::string cache = (dir / "cache").string();
    CHECK(cli("ground, own cache", "ground " + scene + " \"the sofa\" --agent vlm" + vlm + " --cache " +
                                       cache + " --out " + (dir / "o-ground").string())
              .exit_code == 0);
    const size_t requests = server.count();
    CHECK(cli("ground, replayed", "ground " + scene + " \"the sofa\" --agent vlm" + vlm + " --cache " +
                                      cache + " --replay --out " + (dir / "o-replay").string())
              .exit_code == 0);
    CHECK(server.count() == requests); // the replay came from the cache written above
    CHECK(cli("ground, default cache", "ground " + scene + " \"the lamp\" --agent vlm" + vlm + " --out " +
                                           (dir / "o-default").string())
              .exit_code == 0);
    CHECK(cli("compare", "compare " + scene + " \"the sofa\" --agent vlm" + vlm + " --no-cache --out " +
                             (dir / "o-compare").string())
              .exit_code == 0);
    CHECK(cli("vlm-check", "vlm-check" + vlm + " --out " + (dir / "o-check").string()).exit_code == 0);
    CHECK(cli("vlm-check, cached",
              "vlm-check" + vlm + " --cache " + cache + " --out " + (dir / "o-check-cached").string())
              .exit_code == 0);
    CHECK(cli("vlm-check, refused", "vlm-check --vlm-url " + refusing.base_url() +
                                        " --model m --size 200 --retries 1 --out " +
                                        (dir / "o-refused").string())
              .exit_code != 0);
    CHECK(refusing.count() >= 1);

    // The server did get the key, so a miss below means it was kept out, not never sent.
    REQUIRE(server.count() > 0);
    CHECK(server.received().front().headers.find("Authorization")->second == "Bearer " + kKey);
    for (const auto& r : runs) {
        INFO(r.what << ":\n" << r.result.output);
        CHECK(r.result.output.find(kKey) == std::string::npos);
    }
    CHECK(std::filesystem::exists(dir / "cache"));
    CHECK(std::filesystem::exists(dir / "xdg" / "seeground" / "vlm")); // the default cache was written
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path())) {
        if (!e.is_regular_file()) continue;
        INFO(e.path().string());
        CHECK(sgtest::slurp(e.path()).find(kKey) == std::string::npos);
    }
}
