#include "util/base64.h"
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::fast_config;
using sgtest::kClientSentinelKey;
using sgtest::TestServer;
using sgtest::text_request;

TEST_CASE("chat client: request shape with image bytes and key placement", "[vlm][client]") {
    ::setenv("SEEGROUND_API_KEY", kClientSentinelKey, 1);
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("Predicted ID: 4"), "application/json");
    });
    ChatClient client(fast_config(server));
    CHECK(client.has_api_key());

    ImageRgb image(32, 20, 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            auto* p = image.at(x, y);
            p[0] = uint8_t(x * 8), p[1] = uint8_t(y * 12), p[2] = uint8_t((x + y) % 2 ? 255 : 0);
        }
    auto encoded = std::make_shared<const EncodedImage>(encode_prompt_image(image, {}));
    ChatRequest request = text_request("");
    request.messages[1].content = {ContentPart{"", encoded},
                                   ContentPart{"Objects: chair 4 at (1, 2)", nullptr}};

    const ChatResponse r = client.complete(request);
    CHECK(r.text == "Predicted ID: 4");
    CHECK(r.usage.prompt == 11);
    CHECK(r.usage.completion == 7);
    CHECK(r.usage.total == 18);
    CHECK(r.finish_reason == "stop");
    CHECK(r.latency_ms > 0.0);
    REQUIRE(r.attempts.size() == 1);
    CHECK(r.attempts[0].http_status == 200);
    CHECK(r.attempts[0].error.empty());

    const auto got = server.received();
    REQUIRE(got.size() == 1);
    CHECK(got[0].path == "/v1/chat/completions");
    CHECK(got[0].body.find(kClientSentinelKey) == std::string::npos);
    for (const auto& [name, value] : got[0].headers)
        if (value.find(kClientSentinelKey) != std::string::npos) CHECK(name == "Authorization");
    CHECK(got[0].headers.find("Authorization")->second == std::string("Bearer ") + kClientSentinelKey);

    const auto body = got[0].json();
    CHECK(body["model"] == "test-model");
    CHECK(body["temperature"] == 0.0);
    CHECK(body["max_tokens"] == 64);
    CHECK(body["seed"] == 7);
    const auto& messages = body["messages"];
    REQUIRE(messages.size() == 2);
    CHECK(messages[0]["role"] == "system");
    CHECK(messages[0]["content"] == "You are terse.");
    CHECK(messages[1]["role"] == "user");
    const auto& parts = messages[1]["content"];
    REQUIRE(parts.size() == 2);
    CHECK(parts[1] == nlohmann::json{{"type", "text"}, {"text", "Objects: chair 4 at (1, 2)"}});
    CHECK(parts[0]["type"] == "image_url");
    const std::string url = parts[0]["image_url"]["url"];
    const std::string prefix = "data:image/png;base64,";
    REQUIRE(url.rfind(prefix, 0) == 0);
    const ImageRgb decoded = decode_image(base64_decode(url.substr(prefix.size())));
    CHECK(decoded.width == 32);
    CHECK(decoded.height == 20);
    CHECK(decoded.pixels == image.pixels);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("chat client: downscaled JPEG images and array content answers", "[vlm][client]") {
    ::unsetenv("SEEGROUND_API_KEY");
    ::unsetenv("OPENAI_API_KEY");
    TestServer server([](const auto&, auto& res, int) {
        const nlohmann::json body = {
            {"choices",
             {{{"message",
                {{"role", "assistant"},
                 {"content",
                  {{{"type", "text"}, {"text", "Predicted "}}, {{"type", "text"}, {"text", "ID: 2"}}}}}}}}}};
        res.set_content(body.dump(), "application/json");
    });
    ChatClient client(fast_config(server));
    CHECK_FALSE(client.has_api_key());
    ImageEncoding encoding;
    encoding.format = ImageFormat::Jpeg;
    encoding.max_side = 50;
    auto encoded =
        std::make_shared<const EncodedImage>(encode_prompt_image(ImageRgb(200, 100, 128), encoding));
    ChatRequest request = text_request("which?");
    request.messages[1].content.push_back({"", encoded});
    const auto r = client.complete(request);
    CHECK(r.text == "Predicted ID: 2");
    CHECK(r.usage.total == 0);

    const auto got = server.received();
    REQUIRE(got.size() == 1);
    CHECK(got[0].headers.count("Authorization") == 0);
    const std::string url = got[0].json()["messages"][1]["content"][1]["image_url"]["url"];
    const std::string prefix = "data:image/jpeg;base64,";
    REQUIRE(url.rfind(prefix, 0) == 0);
    const ImageRgb decoded = decode_image(base64_decode(url.substr(prefix.size())));
    CHECK(decoded.width == 50);
    CHECK(decoded.height == 25);
    CHECK(std::abs(int(decoded.at(10, 10)[0]) - 128) <= 3);
}

TEST_CASE("chat client: other 4xx fail at once with the server's message", "[vlm][client]") {
    ::setenv("SEEGROUND_API_KEY", kClientSentinelKey, 1);
    TestServer server([](const httplib::Request& req, auto& res, int) {
        res.status = req.body.find("wrong-model") != std::string::npos ? 404 : 401;
        // Like some real APIs, echo the key back; it must not survive into our error.
        res.set_content(
            nlohmann::json{{"error",
                            {{"message", res.status == 404 ? "model 'wrong-model' does not exist"
                                                           : "Incorrect API key provided: " +
                                                                 req.get_header_value("Authorization")}}}}
                .dump(),
            "application/json");
    });
    auto config = fast_config(server);
    config.model = "wrong-model";
    ChatClient client(config);
    try {
        client.complete(text_request("x"));
        FAIL("expected an error");
    } catch (const ChatError& e) {
        CHECK_THAT(e.what(), Contains("HTTP 404") && Contains("model 'wrong-model' does not exist") &&
                                 Contains(server.base_url() + "/chat/completions") &&
                                 Contains("wrong-model") && Contains("1 attempt"));
        CHECK(e.attempts().size() == 1);
    }
    config.model = "m";
    ChatClient unauthorised(config);
    try {
        unauthorised.complete(text_request("x"));
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Contains("HTTP 401") && Contains("[redacted]"));
        CHECK(std::string(e.what()).find(kClientSentinelKey) == std::string::npos);
    }
    CHECK(server.count() == 2);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("chat client: an unreadable 200 body is an error naming the request", "[vlm][client]") {
    TestServer server(
        [](const auto&, auto& res, int) { res.set_content("{\"choices\": []}", "application/json"); });
    ChatClient client(fast_config(server));
    CHECK_THROWS_WITH(client.complete(text_request("x")), Contains("no choices") && Contains("test-model"));
    CHECK(server.count() == 1);
}
