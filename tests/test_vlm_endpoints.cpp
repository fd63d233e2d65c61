// Several replicas of one model: the least busy endpoint with room under its own limit gets each
// request, and an endpoint that refuses connections is rested while the others carry the load.
#include "vlm/endpoint_set.h"
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <thread>

using namespace sg;
using sgtest::completion;
using sgtest::fast_config;
using sgtest::TestServer;
using sgtest::text_request;

TEST_CASE("endpoint set: least busy first, limits hold, a failed endpoint rests", "[vlm][endpoints]") {
    EndpointSet set({"a", "b", "c"}, 2, 150, 1000);
    std::vector<size_t> got;
    for (int i = 0; i < 6; ++i)
        got.push_back(set.acquire(nullptr));
    for (size_t k = 0; k < 3; ++k) // two each: never a third on one before every endpoint has two
        CHECK(std::count(got.begin(), got.end(), k) == 2);
    std::atomic<bool> cancel{true};
    CHECK(set.acquire(&cancel) == set.size()); // all full: a cancelled wait gives up

    set.release(1, true); // b refused a connection
    CHECK(set.resting(1));
    set.release(0, false);
    set.release(0, false);
    CHECK(set.acquire(nullptr) == 0); // b has room but rests
    CHECK(set.acquire(nullptr) == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    CHECK_FALSE(set.resting(1));
    CHECK(set.acquire(nullptr) == 1); // back after its rest

    EndpointSet lone({"only"}, 0, 10000, 10000);
    lone.release(lone.acquire(nullptr), true);
    CHECK(lone.resting(0));
    CHECK(lone.acquire(nullptr) == 0); // every endpoint rests: the request is the probe
}

TEST_CASE("chat client: requests spread over replicas, each within its own limit", "[vlm][endpoints]") {
    std::vector<std::unique_ptr<TestServer>> servers;
    for (int i = 0; i < 3; ++i) {
        servers.push_back(std::make_unique<TestServer>([&servers, i](const auto&, auto& res, int) {
            servers[size_t(i)]->wait(std::chrono::milliseconds(80));
            res.set_content(completion("from " + std::to_string(i)), "application/json");
        }));
    }
    auto config = fast_config(*servers[0]);
    config.replica_urls = {servers[1]->base_url(), servers[2]->base_url()};
    config.endpoint_limit = 2;
    ChatClient client(config);
    std::vector<std::thread> threads;
    std::atomic<int> answered{0};
    for (int i = 0; i < 18; ++i)
        threads.emplace_back([&] {
            if (!client.complete(text_request("x")).text.empty()) ++answered;
        });
    for (auto& t : threads)
        t.join();
    CHECK(answered == 18);
    for (const auto& s : servers) {
        CHECK(s->max_in_flight() <= 2);
        CHECK(s->count() >= 4);
    }
}

TEST_CASE("chat client: a replica that refuses connections is rested and the others answer",
          "[vlm][endpoints]") {
    TestServer live(
        [](const auto&, auto& res, int) { res.set_content(completion("ok"), "application/json"); });
    auto config = fast_config(live);
    const std::string dead = "http://127.0.0.1:" + std::to_string(sgtest::unused_port()) + "/v1";
    config.base_url = dead;
    config.replica_urls = {live.base_url()};
    config.max_attempts = 2;
    config.backoff_base_ms = 2000; // a failover must not wait this out
    ChatClient client(config);
    const auto t0 = std::chrono::steady_clock::now();
    int via_dead = 0;
    for (int i = 0; i < 10; ++i) {
        const ChatResponse r = client.complete(text_request("x"));
        CHECK(r.text == "ok");
        for (const auto& a : r.attempts)
            via_dead += a.endpoint == dead + "/chat/completions";
        CHECK(r.attempts.back().endpoint == live.base_url() + "/chat/completions");
    }
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
    CHECK(via_dead == 1); // tried once, then rested for the rest of the run
    CHECK(live.count() == 10);
}
