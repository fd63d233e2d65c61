#include "vlm/request_pool.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

using namespace sg;
using namespace std::chrono_literals;
using sgtest::completion;
using sgtest::TestServer;

namespace {
ChatConfig config_for(const TestServer& server) {
    ChatConfig c;
    c.base_url = server.base_url();
    c.model = "m";
    c.request_timeout_ms = 3000;
    c.max_attempts = 1;
    return c;
}
} // namespace

TEST_CASE("request pool: requests really overlap but never beyond the limit", "[vlm][pool]") {
    TestServer* self = nullptr;
    TestServer server([&self](const httplib::Request& req, auto& res, int) {
        self->wait(150ms);
        res.set_content(
            completion(
                "echo " +
                nlohmann::json::parse(req.body)["messages"][0]["content"][0]["text"].get<std::string>()),
            "application/json");
    });
    self = &server;
    ChatClient client(config_for(server));
    RequestPool pool(4);
    CHECK(pool.max_in_flight() == 4);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::future<ChatResponse>> futures;
    for (int i = 0; i < 8; ++i)
        futures.push_back(pool.submit(client, ChatRequest{{ChatMessage::text("user", std::to_string(i))}}));
    for (int i = 0; i < 8; ++i)
        CHECK(futures[i].get().text == "echo " + std::to_string(i));
    const double elapsed =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    CHECK(server.max_in_flight() == 4);
    // Two waves of 150 ms, not eight.
    CHECK(elapsed < 8 * 150.0 * 0.6);
}

TEST_CASE("request pool: a per-endpoint limit holds back one endpoint but not the others", "[vlm][pool]") {
    TestServer* a_self = nullptr;
    TestServer* b_self = nullptr;
    TestServer a([&a_self](const auto&, auto& res, int) {
        a_self->wait(100ms);
        res.set_content(completion("a"), "application/json");
    });
    TestServer b([&b_self](const auto&, auto& res, int) {
        b_self->wait(100ms);
        res.set_content(completion("b"), "application/json");
    });
    a_self = &a;
    b_self = &b;
    ChatClient ca(config_for(a)), cb(config_for(b));
    RequestPool pool(6);
    pool.set_endpoint_limit(ca.config().endpoint(), 2);
    std::vector<std::future<ChatResponse>> futures;
    for (int i = 0; i < 6; ++i)
        futures.push_back(pool.submit(ca, ChatRequest{{ChatMessage::text("user", "x")}}));
    for (int i = 0; i < 4; ++i)
        futures.push_back(pool.submit(cb, ChatRequest{{ChatMessage::text("user", "y")}}));
    for (auto& f : futures)
        f.get();
    CHECK(a.max_in_flight() == 2);
    CHECK(b.max_in_flight() == 4);
    CHECK(a.count() == 6);
    CHECK(b.count() == 4);
}

TEST_CASE("request pool: exceptions travel through the future and queued work finishes on destruction",
          "[vlm][pool]") {
    std::atomic<int> done{0};
    std::future<int> failing;
    {
        RequestPool pool(2);
        failing = pool.submit("e", []() -> int { throw Error("boom"); });
        for (int i = 0; i < 10; ++i)
            pool.submit("e", [&done] {
                std::this_thread::sleep_for(1ms);
                ++done;
            });
    }
    CHECK(done == 10);
    CHECK_THROWS_WITH(failing.get(), "boom");
}
