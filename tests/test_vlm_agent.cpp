#include "agent/vlm_agent.h"
#include "util/base64.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::TempDir;
using sgtest::TestServer;

namespace {

const char* kSentinelKey = "sk-SENTINEL-agent-77ab-do-not-leak";

Scene test_scene() {
    Scene s;
    s.name = "scene_test";
    for (auto [id, label] :
         std::vector<std::pair<int, const char*>>{{3, "chair"}, {5, "table"}, {7, "chair"}, {9, "window"}}) {
        Object o;
        o.id = id;
        o.label = label;
        o.box = Box{{float(id), 0, 0.5f}, {0.5f, 0.5f, 1}};
        s.objects.push_back(o);
    }
    return s;
}

ImageRgb test_image() {
    ImageRgb image(40, 30, 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            auto* p = image.at(x, y);
            p[0] = uint8_t(x * 6), p[1] = uint8_t(y * 8), p[2] = uint8_t(x ^ y);
        }
    return image;
}

VlmAgentConfig agent_config(const TestServer& server) {
    VlmAgentConfig c;
    c.chat.base_url = server.base_url();
    c.chat.model = "test-vlm";
    c.chat.max_attempts = 2;
    c.chat.backoff_base_ms = 10;
    c.chat.backoff_max_ms = 20;
    c.chat.request_timeout_ms = 3000;
    return c;
}

// Everything an agent needs to choose, owning what ChoiceContext refers to.
struct ChoiceFixture {
    QueryText query{"q-17", "scene_test", "the chair closest to the window"};
    Scene scene = test_scene();
    ParsedQuery parsed{"chair", {"window"}, nlohmann::json::object()};
    ImageRgb image = test_image();
    ChoiceContext context() const {
        ChoiceContext c{query,  scene,
                        parsed, {3, 7},
                        {9},    Camera{},
                        &image, "id 3 chair: 1.2 m left of the window\nid 7 chair: 4.0 m right of the window",
                        {3, 7}};
        return c;
    }
};

std::string user_text(const nlohmann::json& message) {
    std::string all;
    if (message["content"].is_string()) return message["content"];
    for (const auto& p : message["content"])
        if (p["type"] == "text") all += p["text"].get<std::string>();
    return all;
}

} // namespace

TEST_CASE("vlm agent: parse asks with labels and a system prompt and reads fenced JSON", "[vlm][agent]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(
            completion("Here it is:\n```json\n{'Target': 'chair', 'Anchor': ['window',],}\n```", 30, 9),
            "application/json");
    });
    VlmAgent agent(agent_config(server));
    CHECK(agent.name() == "vlm:test-vlm");
    std::vector<Exchange> log;
    const auto parsed =
        agent.parse({"q-1", "s", "the chair by the window"}, {"chair", "window", "chair"}, log);
    CHECK(parsed.target == "chair");
    CHECK(parsed.anchors == std::vector<std::string>{"window"});
    REQUIRE(log.size() == 1);
    CHECK(log[0].stage == "parse");
    CHECK_THAT(log[0].request, Contains("the chair by the window"));
    CHECK(log[0].attempts == 1);
    CHECK(log[0].latency_ms > 0.0);
    CHECK(log[0].meta["tokens"]["total"] == 39);
    CHECK(log[0].meta["cache_hit"] == false);

    const auto body = server.received().at(0).json();
    REQUIRE(body["messages"].size() == 2);
    CHECK(body["messages"][0]["role"] == "system");
    CHECK(body["messages"][1]["role"] == "user");
    CHECK_THAT(user_text(body["messages"][1]),
               Contains("chair, window") && Contains("the chair by the window"));
}

TEST_CASE("vlm agent: a garbage parse answer gives an empty target / not an error", "[vlm][agent]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("I like turtles."), "application/json");
    });
    VlmAgent agent(agent_config(server));
    std::vector<Exchange> log;
    const auto parsed = agent.parse({"q", "s", "whatever"}, {"chair"}, log);
    CHECK(parsed.target.empty());
    CHECK(parsed.anchors.empty());
    REQUIRE(log.size() == 1);
    CHECK(log[0].response == "I like turtles.");
    CHECK(log[0].meta.contains("parse_error"));
}

TEST_CASE("vlm agent: choose sends image / spatial text and query - key only in the header", "[vlm][agent]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("**Predicted ID**: 3\nReason: it is the chair nearest the window."),
                        "application/json");
    });
    VlmAgent agent(agent_config(server));
    ChoiceFixture f;
    std::vector<Exchange> log;
    const Choice choice = agent.choose(f.context(), log);
    CHECK(choice.id == 3);
    CHECK(choice.reason == "it is the chair nearest the window.");
    REQUIRE(log.size() == 1);
    CHECK(log[0].stage == "choose");
    CHECK(log[0].meta["accepted"] == true);
    CHECK_THAT(log[0].request, Contains("<image sha256="));
    CHECK(log[0].request.find("base64") == std::string::npos);

    const auto got = server.received();
    REQUIRE(got.size() == 1);
    CHECK(got[0].body.find(kSentinelKey) == std::string::npos);
    CHECK(got[0].headers.find("Authorization")->second == std::string("Bearer ") + kSentinelKey);
    const auto body = got[0].json();
    REQUIRE(body["messages"].size() == 2);
    CHECK(body["messages"][0]["role"] == "system");
    const auto& parts = body["messages"][1]["content"];
    REQUIRE(parts.size() == 2);
    REQUIRE(parts[0]["type"] == "image_url");
    const std::string url = parts[0]["image_url"]["url"];
    REQUIRE(url.rfind("data:image/png;base64,", 0) == 0);
    const ImageRgb decoded = decode_image(base64_decode(url.substr(22)));
    CHECK(decoded.width == 40);
    CHECK(decoded.height == 30);
    CHECK(decoded.pixels == f.image.pixels);
    const std::string text = parts[1]["text"];
    CHECK_THAT(text, Contains("id 7 chair: 4.0 m right of the window") &&
                         Contains("the chair closest to the window") && Contains("3, 7"));
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("vlm agent: an unmarked id gets one corrective turn / then no choice", "[vlm][agent]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("Predicted ID: 99\nReason: biggest chair."), "application/json");
    });
    VlmAgent agent(agent_config(server));
    ChoiceFixture f;
    std::vector<Exchange> log;
    const Choice choice = agent.choose(f.context(), log);
    CHECK_FALSE(choice.id.has_value());
    CHECK_THAT(choice.reason, Contains("99") && Contains("1 corrective turn"));
    REQUIRE(log.size() == 2);
    CHECK(log[0].meta["accepted"] == false);
    CHECK(log[1].meta["turn"] == 1);
    CHECK(log[1].meta["predicted_id"] == 99);

    const auto got = server.received();
    REQUIRE(got.size() == 2);
    const auto follow_up = got[1].json()["messages"];
    REQUIRE(follow_up.size() == 4);
    CHECK(follow_up[2]["role"] == "assistant");
    CHECK(follow_up[2]["content"] == "Predicted ID: 99\nReason: biggest chair.");
    CHECK(follow_up[3]["role"] == "user");
    CHECK_THAT(user_text(follow_up[3]), Contains("99") && Contains("3, 7"));
    CHECK(follow_up[1]["content"][0]["type"] == "image_url"); // the picture is still in the conversation
}

TEST_CASE("vlm agent: corrections recover / count is configurable / garbage is corrected too",
          "[vlm][agent]") {
    TestServer server([](const httplib::Request& req, auto& res, int) {
        const auto messages = nlohmann::json::parse(req.body)["messages"];
        // Garbage first, then an unmarked id, then a good one.
        const char* answer = messages.size() == 2   ? "Hmm, hard to say."
                             : messages.size() == 4 ? "ID 5"
                                                    : "Predicted ID: 7";
        res.set_content(completion(answer), "application/json");
    });
    auto config = agent_config(server);
    config.corrective_turns = 2;
    VlmAgent agent(config);
    ChoiceFixture f;
    std::vector<Exchange> log;
    const Choice choice = agent.choose(f.context(), log);
    CHECK(choice.id == 7);
    REQUIRE(log.size() == 3);
    CHECK_THAT(log[0].meta["problem"].get<std::string>(), Contains("Predicted ID"));
    CHECK_THAT(log[1].meta["problem"].get<std::string>(), Contains("ID 5"));

    config.corrective_turns = 0;
    VlmAgent strict(config);
    log.clear();
    CHECK_FALSE(strict.choose(f.context(), log).id.has_value());
    CHECK(log.size() == 1);
}

TEST_CASE("vlm agent: cached rerun sends nothing and matches - replay misses fail loudly", "[vlm][agent]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
    TestServer server([](const httplib::Request& req, auto& res, int) {
        const bool parse = req.body.find("Predicted ID") == std::string::npos;
        res.set_content(completion(parse ? R"({"Target": "chair", "Anchor": ["window"]})"
                                         : "Predicted ID: 7\nReason: r."),
                        "application/json");
    });
    TempDir dir("agent-cache");
    auto config = agent_config(server);
    config.cache_dir = dir.path() / "cache";
    config.transcript_path = dir.path() / "out" / "transcript.jsonl";
    ChoiceFixture f;
    auto run = [&](VlmAgent& agent, std::vector<Exchange>& log) {
        const auto parsed = agent.parse(f.query, {"chair", "table", "window"}, log);
        const auto choice = agent.choose(f.context(), log);
        return std::make_pair(parsed, choice);
    };
    std::vector<Exchange> first_log, second_log;
    VlmAgent first(config);
    const auto first_result = run(first, first_log);
    CHECK(server.count() == 2);
    VlmAgent second(config);
    const auto second_result = run(second, second_log);
    CHECK(server.count() == 2); // zero new requests
    CHECK(second_result.first.target == first_result.first.target);
    CHECK(second_result.first.anchors == first_result.first.anchors);
    CHECK(second_result.second.id == first_result.second.id);
    CHECK(second_result.second.reason == first_result.second.reason);
    REQUIRE(second_log.size() == 2);
    for (size_t i = 0; i < 2; ++i) {
        CHECK(second_log[i].meta["cache_hit"] == true);
        CHECK(second_log[i].attempts == 0);
        CHECK(second_log[i].response == first_log[i].response);
    }

    config.cache_mode = CacheMode::Replay;
    VlmAgent replay(config);
    std::vector<Exchange> log;
    CHECK(replay.parse(f.query, {"chair", "table", "window"}, log).target == "chair");
    CHECK_THROWS_WITH(replay.parse({"q-new", "s", "a different query"}, {"chair"}, log), Contains("replay"));
    REQUIRE(log.size() == 2);
    CHECK_THAT(log[1].meta["error"].get<std::string>(), Contains("no entry for key"));
    CHECK(server.count() == 2);

    // The key reached the server's header, and nothing else.
    CHECK(sgtest::slurp_tree(dir.path()).find(kSentinelKey) == std::string::npos);
    std::istringstream lines(sgtest::slurp(config.transcript_path));
    int n = 0;
    for (std::string line; std::getline(lines, line); ++n)
        CHECK(nlohmann::json::parse(line).contains("cache_hit"));
    CHECK(n == 6); // 2 fetched + 2 cached + 1 replayed + 1 failed
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("vlm agent: transcript records every exchange with images by hash and no key", "[vlm][agent]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
    TestServer server([](const auto&, auto& res, int i) {
        if (i == 0) {
            res.status = 503;
            res.set_content("busy", "text/plain");
            return;
        }
        res.set_content(completion("Predicted ID: 3"), "application/json");
    });
    TempDir dir("agent-transcript");
    auto config = agent_config(server);
    config.transcript_path = dir.path() / "transcript.jsonl";
    VlmAgent agent(config);
    ChoiceFixture f;
    std::vector<Exchange> log;
    CHECK(agent.choose(f.context(), log).id == 3);
    REQUIRE(log.size() == 1);
    CHECK(log[0].attempts == 2);
    CHECK(log[0].meta["attempt_log"][0]["http_status"] == 503);

    const std::string text = sgtest::slurp(config.transcript_path);
    CHECK(text.find(kSentinelKey) == std::string::npos);
    CHECK(text.find("base64") == std::string::npos);
    const auto line = nlohmann::json::parse(text);
    CHECK(line["stage"] == "choose");
    CHECK(line["query_id"] == "q-17");
    CHECK(line["attempts"].size() == 2);
    const std::string sha = line["request"]["messages"][1]["content"][0]["image_url"]["image_sha256"];
    CHECK(read_png(dir.path() / "images" / (sha + ".png")).pixels == f.image.pixels);
    CHECK(sgtest::slurp_tree(dir.path()).find(kSentinelKey) == std::string::npos);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("vlm agent: request failures are logged / then rethrown", "[vlm][agent]") {
    TestServer server([](const auto&, auto& res, int) {
        res.status = 400;
        res.set_content(R"({"error": {"message": "image too large"}})", "application/json");
    });
    VlmAgent agent(agent_config(server));
    ChoiceFixture f;
    std::vector<Exchange> log;
    CHECK_THROWS_WITH(agent.choose(f.context(), log), Contains("HTTP 400") && Contains("image too large"));
    REQUIRE(log.size() == 1);
    CHECK_THAT(log[0].meta["error"].get<std::string>(), Contains("image too large"));
    CHECK(log[0].attempts == 1);
    CHECK(server.count() == 1);
}

TEST_CASE("vlm agent: a data folder override is used and its templates checked", "[vlm][agent]") {
    TempDir dir("agent-data");
    std::filesystem::create_directories(dir.path() / "prompts");
    std::filesystem::copy_file(default_data_dir() / "prompts" / "choose.txt",
                               dir.path() / "prompts" / "choose.txt");
    std::ofstream(dir.path() / "prompts" / "parse.txt") << "[user]\nParse {query} using {scene_graph}\n";
    VlmAgentConfig config;
    config.data_dir = dir.path();
    CHECK_THROWS_WITH(VlmAgent(config), Contains("parse.txt") && Contains("{scene_graph}"));

    std::ofstream(dir.path() / "prompts" / "parse.txt") << "[user]\nOnly this: {query}\n";
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("{\"Target\": \"x\"}"), "application/json");
    });
    config.chat = agent_config(server).chat;
    VlmAgent agent(config);
    std::vector<Exchange> log;
    CHECK(agent.parse({"q", "s", "hello"}, {}, log).target == "x");
    const auto messages = server.received().at(0).json()["messages"];
    REQUIRE(messages.size() == 1); // no [system] section, no system message
    CHECK(user_text(messages[0]) == "Only this: hello");
}
