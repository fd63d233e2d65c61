// Retries and failure modes of the chat client: rate limits, server errors, timeouts, hang-ups, floods.
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>

using namespace sg;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::fast_config;
using sgtest::gap_ms;
using sgtest::TestServer;
using sgtest::text_request;

TEST_CASE("chat client: 429 waits for Retry-After up to the cap", "[vlm][client]") {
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

TEST_CASE("chat client: a slow server times out and is retried within a bounded wait", "[vlm][client]") {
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

TEST_CASE("chat client: a dropped connection is retried and a refused one fails cleanly", "[vlm][client]") {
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
