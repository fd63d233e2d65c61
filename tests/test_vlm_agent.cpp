#include "util/base64.h"
#include "vlm_agent_fixture.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::agent_config;
using sgtest::ChoiceFixture;
using sgtest::completion;
using sgtest::kAgentSentinelKey;
using sgtest::TestServer;
using sgtest::user_text;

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

TEST_CASE("vlm agent: a garbage parse answer gives an empty target rather than an error", "[vlm][agent]") {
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

TEST_CASE("vlm agent: choose sends image plus spatial text plus query with the key only in the header",
          "[vlm][agent]") {
    ::setenv("SEEGROUND_API_KEY", kAgentSentinelKey, 1);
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
    CHECK(got[0].body.find(kAgentSentinelKey) == std::string::npos);
    CHECK(got[0].headers.find("Authorization")->second == std::string("Bearer ") + kAgentSentinelKey);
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

TEST_CASE("vlm agent: an unmarked id gets one corrective turn and then no choice", "[vlm][agent]") {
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

TEST_CASE("vlm agent: corrections recover with a configurable count and garbage is corrected too",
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
