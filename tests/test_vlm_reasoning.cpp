// Reasoning models against a loopback server: <think> blocks and reasoning_content are kept but never
// read for the answer, and an answer cut off by the token budget is retried once with a larger budget
// or becomes an error, never a guess from a draft.
#include "vlm/answer_parse.h"
#include "vlm_agent_fixture.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::agent_config;
using sgtest::ChoiceFixture;
using sgtest::TestServer;

namespace {
// A completion with a finish reason and, optionally, a separate reasoning field.
std::string reasoning_completion(const std::string& content, const std::string& finish,
                                 const std::string& reasoning = "") {
    nlohmann::json message = {{"role", "assistant"}, {"content", content}};
    if (!reasoning.empty()) message["reasoning_content"] = reasoning;
    return nlohmann::json{{"model", "reasoner"},
                          {"choices", {{{"index", 0}, {"message", message}, {"finish_reason", finish}}}},
                          {"usage", {{"prompt_tokens", 10}, {"completion_tokens", 5}, {"total_tokens", 15}}}}
        .dump();
}
} // namespace

TEST_CASE("answer text: think blocks are set aside, open or closed", "[vlm][answer][reasoning]") {
    CHECK(answer_without_thinking("<think>Target bed?</think>\n{\"Target\": \"lamp\"}") ==
          "\n{\"Target\": \"lamp\"}");
    // Chat templates that open the block themselves: only the closing tag reaches the client.
    CHECK(answer_without_thinking("maybe ID 7 ... </think>Predicted ID: 3") == "Predicted ID: 3");
    CHECK(answer_without_thinking("<think>first</think>x<THINK>second</Think>Predicted ID: 4") ==
          "Predicted ID: 4");
    CHECK(answer_without_thinking("<think>ID 7 looks right but") == "");
    CHECK(answer_without_thinking("Predicted ID: 5") == "Predicted ID: 5");
}

TEST_CASE("vlm agent: the draft inside a think block is not the answer", "[vlm][agent][reasoning]") {
    TestServer server([](const httplib::Request& req, auto& res, int) {
        const bool choose = req.body.find("image_url") != std::string::npos;
        res.set_content(reasoning_completion(
                            choose ? "<think>ID 7 is a chair too. Predicted ID: 7?</think>\nPredicted ID: 3"
                                   : "<think>{\"Target\": \"bed\", \"Anchor\": []}</think>\n"
                                     "{\"Target\": \"chair\", \"Anchor\": [\"window\"]}",
                            "stop", "the server's separate reasoning"),
                        "application/json");
    });
    VlmAgent agent(agent_config(server));
    std::vector<Exchange> log;
    const auto parsed = agent.parse({"q", "s", "the chair by the window"}, {"chair", "window", "bed"}, log);
    CHECK(parsed.target == "chair");
    CHECK(parsed.anchors == std::vector<std::string>{"window"});
    CHECK_THAT(log.back().response, Contains("<think>")); // the transcript keeps it all
    CHECK(log.back().meta["reasoning"] == "the server's separate reasoning");

    ChoiceFixture f;
    const Choice c = agent.choose(f.context(), log);
    REQUIRE(c.id);
    CHECK(*c.id == 3);
}

TEST_CASE("vlm agent: reasoning_content is never read for the answer", "[vlm][agent][reasoning]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(reasoning_completion("I cannot tell.", "stop", "Predicted ID: 7"),
                        "application/json");
    });
    auto config = agent_config(server);
    config.corrective_turns = 0;
    VlmAgent agent(config);
    ChoiceFixture f;
    std::vector<Exchange> log;
    const Choice c = agent.choose(f.context(), log);
    CHECK_FALSE(c.id);
    CHECK(log.back().meta["reasoning"] == "Predicted ID: 7");
}

TEST_CASE("vlm agent: an answer cut off by length is retried once with the larger budget",
          "[vlm][agent][reasoning]") {
    TestServer server([](const httplib::Request& req, auto& res, int) {
        const int budget = nlohmann::json::parse(req.body).value("max_tokens", 0);
        res.set_content(budget < 1000 ? reasoning_completion("<think>ID 7 might be it, but", "length")
                                      : reasoning_completion("<think>checked</think>Predicted ID: 3", "stop"),
                        "application/json");
    });
    auto config = agent_config(server);
    config.chat.max_tokens = 256;
    config.retry_max_tokens = 1024;
    VlmAgent agent(config);
    ChoiceFixture f;
    std::vector<Exchange> log;
    const Choice c = agent.choose(f.context(), log);
    REQUIRE(c.id);
    CHECK(*c.id == 3);
    const auto got = server.received();
    REQUIRE(got.size() == 2);
    CHECK(got[0].json()["max_tokens"] == 256);
    CHECK(got[1].json()["max_tokens"] == 1024);
    REQUIRE(log.size() == 2);
    CHECK(log[0].meta["truncated"] == true);
    CHECK_FALSE(log[0].meta.contains("error"));
    CHECK(log[1].meta["budget_retry"] == 1024);
}

TEST_CASE("vlm agent: cut off again, or with no larger budget, is an error, never the draft",
          "[vlm][agent][reasoning]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(reasoning_completion("<think>ID 7 might be it, but", "length"), "application/json");
    });
    ChoiceFixture f;
    SECTION("retried and cut off again") {
        auto config = agent_config(server);
        config.chat.max_tokens = 64;
        config.retry_max_tokens = 256;
        VlmAgent agent(config);
        std::vector<Exchange> log;
        CHECK_THROWS_WITH(agent.choose(f.context(), log),
                          Contains("cut off") && Contains("max_tokens 256") && Contains("--max-tokens"));
        CHECK(server.count() == 2);
        REQUIRE(log.size() == 2);
        CHECK(log.back().meta["truncated"] == true);
        CHECK(log.back().meta.contains("error"));
    }
    SECTION("no retry allowed") {
        auto config = agent_config(server);
        config.chat.max_tokens = 64;
        config.retry_max_tokens = 0;
        VlmAgent agent(config);
        std::vector<Exchange> log;
        CHECK_THROWS_WITH(agent.parse({"q", "s", "x"}, {"chair"}, log), Contains("max_tokens 64"));
        CHECK(server.count() == 1);
    }
    SECTION("the server's own budget (--max-tokens 0) cannot be raised") {
        auto config = agent_config(server);
        config.chat.max_tokens = 0;
        config.retry_max_tokens = 4096;
        VlmAgent agent(config);
        std::vector<Exchange> log;
        CHECK_THROWS_WITH(agent.choose(f.context(), log), Contains("the server's own limit"));
        CHECK(server.count() == 1);
        CHECK_FALSE(server.received().at(0).json().contains("max_tokens"));
    }
}
