#include "vlm/response_cache.h"
#include "vlm_test_server.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::TempDir;
using sgtest::TestServer;

namespace {

const char* kSentinelKey = "sk-SENTINEL-cache-9d2e-do-not-leak";

ChatConfig config_for(const TestServer& server) {
    ChatConfig c;
    c.base_url = server.base_url();
    c.model = "m";
    c.max_attempts = 1;
    return c;
}

ChatRequest request_with_image(uint8_t fill) {
    auto image = std::make_shared<const EncodedImage>(encode_prompt_image(ImageRgb(8, 8, fill), {}));
    ChatRequest r{{ChatMessage::text("system", "s"), ChatMessage::text("user", "which chair?")}};
    r.messages[1].content.push_back({"", image});
    return r;
}

} // namespace

TEST_CASE("cache key: every ingredient matters but the API key stays out", "[vlm][cache]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
    ChatConfig c;
    c.model = "m";
    ChatClient client(c);
    const auto base = cache_key_json(client, request_with_image(10));
    CHECK(base.dump().find(kSentinelKey) == std::string::npos);
    CHECK(base.dump().find("base64") == std::string::npos);
    const auto key = cache_key(base);
    CHECK(key.size() == 64);
    CHECK(cache_key(cache_key_json(client, request_with_image(10))) == key); // deterministic
    CHECK(cache_key(cache_key_json(client, request_with_image(11))) != key); // image bytes

    for (int change = 0; change < 4; ++change) {
        ChatConfig other = c;
        if (change == 0) other.model = "m2";
        if (change == 1) other.base_url = "http://127.0.0.1:9/v1";
        if (change == 2) other.temperature = 0.5;
        if (change == 3) other.seed = 3;
        ChatClient o(other);
        CHECK(cache_key(cache_key_json(o, request_with_image(10))) != key);
    }
    // Retry settings shape no answer, so they do not split the cache.
    ChatConfig retries = c;
    retries.max_attempts = 9;
    retries.request_timeout_ms = 1;
    ChatClient r(retries);
    CHECK(cache_key(cache_key_json(r, request_with_image(10))) == key);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("cache: a second run sends nothing and answers the same", "[vlm][cache]") {
    ::setenv("SEEGROUND_API_KEY", kSentinelKey, 1);
    TestServer server([](const auto&, auto& res, int i) {
        res.set_content(completion("answer " + std::to_string(i), 5, 3), "application/json");
    });
    TempDir dir("cache");
    ChatClient client(config_for(server));
    ResponseCache cache(dir.path(), CacheMode::Normal);
    const auto first = cache.complete(client, request_with_image(1));
    CHECK_FALSE(first.cache_hit);
    CHECK(first.text == "answer 0");
    const auto again = cache.complete(client, request_with_image(1));
    CHECK(again.cache_hit);
    CHECK(again.attempts.empty());
    CHECK(again.text == first.text);
    CHECK(again.usage.total == first.usage.total);
    CHECK(server.count() == 1);
    CHECK(cache.complete(client, request_with_image(2)).text == "answer 1");
    CHECK(server.count() == 2);
    CHECK(sgtest::slurp_tree(dir.path()).find(kSentinelKey) == std::string::npos);

    // Off: neither read nor written.
    ResponseCache off(dir.path(), CacheMode::Off);
    CHECK(off.complete(client, request_with_image(1)).text == "answer 2");
    CHECK(server.count() == 3);
    ::unsetenv("SEEGROUND_API_KEY");
}

TEST_CASE("cache: a replay miss is an error naming the key and a replay hit needs no server",
          "[vlm][cache]") {
    TempDir dir("replay");
    ChatConfig c;
    c.base_url = "http://127.0.0.1:" + std::to_string(sgtest::unused_port()) + "/v1";
    c.model = "m";
    ChatClient client(c);
    ResponseCache replay(dir.path(), CacheMode::Replay);
    const auto request = request_with_image(3);
    const auto key = cache_key(cache_key_json(client, request));
    CHECK_THROWS_WITH(replay.complete(client, request), Contains("replay") && Contains(key));

    ChatResponse stored;
    stored.text = "from disk";
    replay.store(key, cache_key_json(client, request), stored);
    const auto hit = replay.complete(client, request);
    CHECK(hit.text == "from disk");
    CHECK(hit.cache_hit);
}

TEST_CASE("cache: corrupt or foreign entries are misses and get refetched", "[vlm][cache]") {
    TestServer server([](const auto&, auto& res, int i) {
        res.set_content(completion("fresh " + std::to_string(i)), "application/json");
    });
    TempDir dir("corrupt");
    ChatClient client(config_for(server));
    ResponseCache cache(dir.path(), CacheMode::Normal);
    const auto request = request_with_image(4);
    const auto key = cache_key(cache_key_json(client, request));
    CHECK(cache.complete(client, request).text == "fresh 0");
    const auto path = cache.entry_path(key);
    REQUIRE(std::filesystem::exists(path));

    { // torn write
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f << "{\"format\": 1, \"key\": \"" << key << "\", \"resp";
    }
    CHECK_FALSE(cache.load(key));
    CHECK(cache.complete(client, request).text == "fresh 1");
    CHECK(cache.complete(client, request).cache_hit); // rewritten whole

    { // a valid entry stored under another key
        auto entry = nlohmann::json::parse(sgtest::slurp(path));
        entry["key"] = std::string(64, '0');
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f << entry.dump();
    }
    CHECK_FALSE(cache.load(key));
    CHECK(cache.complete(client, request).text == "fresh 2");
    CHECK(server.count() == 3);

    // Empty, binary garbage, the wrong JSON type, and a response of the wrong shape: each is a miss,
    // refetched and overwritten with a whole entry.
    const std::string garbage[] = {"", std::string("\x00\xff\xfe garbage \x80", 14), "[1, 2, 3]",
                                   "{\"format\": 1, \"key\": \"" + key + "\", \"response\": 5}"};
    int expected = 3;
    for (const auto& bytes : garbage) {
        INFO(nlohmann::json(bytes).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        {
            std::ofstream f(path, std::ios::binary | std::ios::trunc);
            f << bytes;
        }
        CHECK_FALSE(cache.load(key));
        CHECK(cache.complete(client, request).text == "fresh " + std::to_string(expected++));
        CHECK(cache.load(key));
    }
    CHECK(server.count() == size_t(expected));
}

TEST_CASE("cache: concurrent writers in threads and processes never tear an entry", "[vlm][cache]") {
    TempDir dir("concurrent");
    ResponseCache cache(dir.path(), CacheMode::Normal);
    const std::string key(64, 'a');
    const nlohmann::json key_json = {{"k", 1}};
    auto response_of = [](char who, int i) {
        ChatResponse r;
        r.text.assign(size_t(2000 + i), 'z'); // long enough for a torn write to show
        r.text.front() = who;
        return r;
    };
    std::vector<pid_t> children;
    for (int p = 0; p < 2; ++p) {
        const pid_t pid = ::fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            for (int i = 0; i < 100; ++i)
                cache.store(key, key_json, response_of(char('p' + p), i));
            ::_exit(0);
        }
        children.push_back(pid);
    }
    std::atomic<int> torn{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 100; ++i) {
                cache.store(key, key_json, response_of(char('a' + t), i));
                if (std::filesystem::exists(cache.entry_path(key)) && !cache.load(key)) ++torn;
            }
        });
    for (auto& th : threads)
        th.join();
    for (pid_t pid : children) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    }
    CHECK(torn == 0);
    REQUIRE(cache.load(key));
    // No temporary files left behind.
    size_t files = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
        files += e.is_regular_file();
    CHECK(files == 1);
}
