#include "util/base64.h"
#include "vlm/chat_client.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>

using namespace sg;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::TestServer;

namespace {

const char* kSentinelKey = "sk-SENTINEL-4f1c9a7e-do-not-leak";

ChatConfig fast_config(const TestServer& server) {
    ChatConfig c;
    c.base_url = server.base_url();
    c.model = "test-model";
    c.max_tokens = 64;
    c.seed = 7;
    c.connect_timeout_ms = 500;
    c.request_timeout_ms = 2000;
    c.max_attempts = 3;
    c.backoff_base_ms = 20;
    c.backoff_max_ms = 40;
    return c;
}

ChatRequest text_request(const std::string& text) {
    return {{ChatMessage::text("system", "You are terse."), ChatMessage::text("user", text)}};
}

double gap_ms(const sgtest::Received& a, const sgtest::Received& b) {
    return std::chrono::duration<double, std::milli>(b.at - a.at).count();
}

} // namespace

TEST_CASE("chat client: request shape / image bytes and key placement", "[vlm][client]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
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
    CHECK(got[0].body.find(kSentinelKey) == std::string::npos);
    for (const auto& [name, value] : got[0].headers)
        if (value.find(kSentinelKey) != std::string::npos) CHECK(name == "Authorization");
    CHECK(got[0].headers.find("Authorization")->second == std::string("Bearer ") + kSentinelKey);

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

TEST_CASE("chat client: 429 waits for Retry-After / capped", "[vlm][client]") {
    TestServer server([](const auto&, auto& res, int i) {
        if (i == 0 || i == 2) {
            res.status = 429;
            res.set_header("Retry-After", i == 0 ? "1" : "120"); // the second is far beyond the cap
            res.set_content(R"({"error": {"message": "slow down"}})", "application/json");
            return;
        }
        res.set_content(completion("ok"), "application/json");
    });
    auto config = fast_config(server);
    config.retry_after_max_ms = 300;
    config.max_attempts = 2;

    config.retry_after_max_ms = 5000;
    ChatClient honouring(config);
    const auto r = honouring.complete(text_request("a"));
    CHECK(r.text == "ok");
    REQUIRE(r.attempts.size() == 2);
    CHECK(r.attempts[0].http_status == 429);
    CHECK_THAT(r.attempts[0].error, Contains("HTTP 429") && Contains("slow down"));
    CHECK(r.attempts[1].wait_before_ms == Approx(1000.0));
    auto got = server.received();
    REQUIRE(got.size() == 2);
    CHECK(gap_ms(got[0], got[1]) >= 950.0);
    CHECK(gap_ms(got[0], got[1]) < 1900.0);

    config.retry_after_max_ms = 300;
    ChatClient capped(config);
    CHECK(capped.complete(text_request("b")).text == "ok");
    got = server.received();
    REQUIRE(got.size() == 4);
    CHECK(gap_ms(got[2], got[3]) >= 280.0);
    CHECK(gap_ms(got[2], got[3]) < 1000.0);
}

TEST_CASE("chat client: 500 then success is retried with backoff", "[vlm][client]") {
    TestServer server([](const auto&, auto& res, int i) {
        if (i == 0) {
            res.status = 500;
            res.set_content("upstream exploded", "text/plain");
        } else {
            res.set_content(completion("fine"), "application/json");
        }
    });
    ChatClient client(fast_config(server));
    const auto r = client.complete(text_request("x"));
    CHECK(r.text == "fine");
    REQUIRE(r.attempts.size() == 2);
    CHECK(r.attempts[0].http_status == 500);
    CHECK_THAT(r.attempts[0].error, Contains("upstream exploded"));
    CHECK(r.attempts[1].wait_before_ms >= 10.0); // half of backoff_base_ms at least
    CHECK(r.attempts[1].wait_before_ms <= 20.0);
    CHECK(server.count() == 2);
}

TEST_CASE("chat client: other 4xx fail at once with the server's message", "[vlm][client]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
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
        CHECK(std::string(e.what()).find(kSentinelKey) == std::string::npos);
    }
    CHECK(server.count() == 2);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("chat client: a slow server times out / is retried / and the wait is bounded", "[vlm][client]") {
    TestServer* self = nullptr;
    TestServer server([&self](const auto&, auto& res, int) {
        self->wait(1500ms);
        res.set_content(completion("late"), "application/json");
    });
    self = &server;
    auto config = fast_config(server);
    config.request_timeout_ms = 150;
    config.max_attempts = 2;
    ChatClient client(config);
    const auto t0 = std::chrono::steady_clock::now();
    try {
        client.complete(text_request("x"));
        FAIL("expected a timeout");
    } catch (const ChatError& e) {
        CHECK_THAT(e.what(), Contains("timed out") && Contains("2 attempts"));
        REQUIRE(e.attempts().size() == 2);
        for (const auto& a : e.attempts()) {
            CHECK(a.http_status == 0);
            CHECK(a.latency_ms < 600.0);
        }
    }
    const double elapsed =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    CHECK(elapsed >= 300.0);
    CHECK(elapsed < 1200.0);
    CHECK(server.count() == 2);
}

TEST_CASE("chat client: a dropped connection is retried - a refused one fails cleanly", "[vlm][client]") {
    TestServer server([](const auto&, httplib::Response& res, int i) {
        if (i == 0) {
            // Promise 1000 bytes, send 10, then hang up.
            res.set_content_provider(1000, "application/json", [](size_t, size_t, httplib::DataSink& sink) {
                sink.write("{\"choices\"", 10);
                return false;
            });
            return;
        }
        res.set_content(completion("recovered"), "application/json");
    });
    ChatClient client(fast_config(server));
    const auto r = client.complete(text_request("x"));
    CHECK(r.text == "recovered");
    REQUIRE(r.attempts.size() == 2);
    CHECK(r.attempts[0].http_status == 0);
    CHECK_FALSE(r.attempts[0].error.empty());

    const int port = sgtest::unused_port();
    ChatConfig config = fast_config(server);
    config.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
    config.max_attempts = 2;
    ChatClient refused(config);
    CHECK_THROWS_WITH(refused.complete(text_request("x")),
                      Contains("127.0.0.1:" + std::to_string(port)) && Contains("2 attempts"));
}

TEST_CASE("chat client: an oversized response is cut off with a clear error", "[vlm][client]") {
    TestServer* self = nullptr;
    std::atomic<size_t> sent{0};
    TestServer server([&](const auto&, httplib::Response& res, int i) {
        if (i == 0) { // declared length: refused before the body arrives
            res.set_content(std::string(300 * 1024, 'x'), "application/json");
            return;
        }
        // Endless chunked stream: only the client's abort can end it (or a 64 MiB safety stop). Fresh
        // random bytes in every chunk, or the server's brotli would shrink the stream to nothing and
        // never touch the socket, and `sent` would not track the wire.
        res.set_chunked_content_provider("application/json", [&](size_t, httplib::DataSink& sink) {
            thread_local std::mt19937 rng(3);
            std::string chunk(64 * 1024, ' ');
            for (char& ch : chunk)
                ch = char('!' + rng() % 90);
            if (self->stopping() || sent > (64u << 20)) return false;
            if (!sink.write(chunk.data(), chunk.size())) return false;
            sent += chunk.size();
            return true;
        });
    });
    self = &server;
    auto config = fast_config(server);
    config.max_response_bytes = 100 * 1024;
    ChatClient client(config);
    for (int i = 0; i < 2; ++i) {
        try {
            client.complete(text_request("x"));
            FAIL("expected an error");
        } catch (const ChatError& e) {
            CHECK_THAT(e.what(),
                       Contains("max_response_bytes") && Contains("102400") && Contains("1 attempt"));
            CHECK(e.attempts().size() == 1);
        }
    }
    CHECK(server.count() == 2);
    CHECK(sent.load() < size_t(4) << 20); // the hang-up was noticed within a chunk or two
}

TEST_CASE("chat client: an unreadable 200 body is an error naming the request", "[vlm][client]") {
    TestServer server(
        [](const auto&, auto& res, int) { res.set_content("{\"choices\": []}", "application/json"); });
    ChatClient client(fast_config(server));
    CHECK_THROWS_WITH(client.complete(text_request("x")), Contains("no choices") && Contains("test-model"));
    CHECK(server.count() == 1);
}
