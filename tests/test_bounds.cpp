// Inputs far beyond what real use produces must end in a clear sg::Error naming what was too big and the
// limit, never in an out-of-memory kill: a 100 MB model response, a megabyte-long query.
#include "agent/offline_agent.h"
#include "cli_runner.h"
#include "ground_no_render.h"
#include "scene/io.h"
#include "scene_builders.h"
#include "scene_test_files.h"
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>

using namespace sg;
using Catch::Matchers::Contains;

namespace {
constexpr size_t kHundredMb = size_t(100) << 20;

// Streams up to 100 MB of filler in 256 KiB chunks, counting what actually went out.
void stream_filler(sgtest::TestServer*& self, std::atomic<size_t>& sent, httplib::DataSink& sink) {
    static const std::string chunk(256 * 1024, 'x');
    while (sent < kHundredMb && !self->stopping()) {
        if (!sink.write(chunk.data(), chunk.size())) return;
        sent += chunk.size();
    }
}

void check_cut_off(sgtest::TestServer& server, const std::atomic<size_t>& sent) {
    const ChatConfig config = sgtest::fast_config(server); // the default max_response_bytes
    REQUIRE(config.max_response_bytes < kHundredMb);
    ChatClient client(config);
    try {
        client.complete(sgtest::text_request("x"));
        FAIL("expected an error");
    } catch (const ChatError& e) {
        // Names the request (URL and model) and the limit.
        CHECK_THAT(e.what(), Contains("chat request to " + server.base_url()) && Contains("test-model") &&
                                 Contains("max_response_bytes") &&
                                 Contains(std::to_string(config.max_response_bytes)));
    }
    // Not retried (the same request gives the same flood) and cut off near the limit, not at 100 MB.
    CHECK(server.count() == 1);
    CHECK(sent.load() < config.max_response_bytes + (size_t(8) << 20));
}
} // namespace

TEST_CASE("bounds: a 100 MB chunked response is cut off at max_response_bytes", "[bounds][vlm][client]") {
    std::atomic<size_t> sent{0};
    sgtest::TestServer* self = nullptr;
    sgtest::TestServer server([&](const httplib::Request&, httplib::Response& res, int) {
        res.set_chunked_content_provider("application/json", [&](size_t, httplib::DataSink& sink) {
            stream_filler(self, sent, sink);
            sink.done();
            return true;
        });
    });
    self = &server;
    check_cut_off(server, sent);
}

TEST_CASE("bounds: a response announcing 100 MB is refused before its body is read",
          "[bounds][vlm][client]") {
    std::atomic<size_t> sent{0};
    sgtest::TestServer* self = nullptr;
    sgtest::TestServer server([&](const httplib::Request&, httplib::Response& res, int) {
        res.set_content_provider(kHundredMb, "application/json",
                                 [&](size_t, size_t, httplib::DataSink& sink) {
                                     stream_filler(self, sent, sink);
                                     return true;
                                 });
    });
    self = &server;
    check_cut_off(server, sent);
}

TEST_CASE("bounds: a megabyte-long utterance is a recorded error naming the query and the limit",
          "[bounds][pipeline]") {
    const Scene scene = test::room_scene();
    OfflineAgent agent;
    const QueryText huge{"q-huge", scene.name, std::string(size_t(1) << 20, 'a')};
    const auto t0 = std::chrono::steady_clock::now();
    const GroundingTrace t = test::ground_no_render(scene, huge, agent);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
    CHECK_FALSE(t.predicted_id);
    CHECK_THAT(t.error, Contains("query 'q-huge'") && Contains("1048576 bytes") &&
                            Contains(std::to_string(kMaxUtteranceBytes)));
    CHECK_THROWS_AS(check_utterance_size(huge), Error);

    // At the limit it is still a query like any other.
    const QueryText at_limit{"q-limit", scene.name, std::string(kMaxUtteranceBytes, 'a')};
    CHECK_NOTHROW(check_utterance_size(at_limit));
    CHECK(test::ground_no_render(scene, at_limit, agent).error.find("kMaxUtteranceBytes") ==
          std::string::npos);
}

TEST_CASE("bounds: ground on the command line refuses an over-long query with an exit code",
          "[bounds][cli]") {
    // 20 kB: over the limit, under Linux's 128 KiB cap on a single argument.
    const auto r = test::run_cli("ground /nonexistent-scene \"" + std::string(20000, 'a') + "\"");
    CHECK(r.exit_code != 0);
    CHECK_THAT(r.output, Contains("query 'cli'") && Contains("20000 bytes") &&
                             Contains(std::to_string(kMaxUtteranceBytes)));
    CHECK(r.output.find("nonexistent-scene") == std::string::npos); // refused before the scene is read
}

TEST_CASE("bounds: a PLY over kMaxPlyBytes is refused by name before anything is read", "[bounds][scene]") {
    test::TempDir dir("bounds_ply");
    const auto path = dir / "huge.ply";
    { std::ofstream(path) << "ply\n"; }
    std::filesystem::resize_file(path, kMaxPlyBytes + 1); // sparse: no disk or time spent
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("kMaxPlyBytes") &&
                                          Contains(std::to_string(kMaxPlyBytes >> 20) + " MiB"));
    CHECK_THROWS_WITH(read_ply(dir.path()), Contains(dir.path().string()));
}
