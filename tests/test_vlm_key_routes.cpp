// Where the API key may travel: plain http only to this machine by its literal address, never through a
// proxy when the request stays on this machine or carries the key over plain http, and credentials a
// user puts into --extra-body reach the server but no file (transcript, cache entry, config.json).
#include "cli_runner.h"
#include "eval_cli_fixture.h"
#include "vlm/credentials.h"
#include "vlm/response_cache.h"
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <thread>

using namespace sg;
using Catch::Matchers::Contains;

namespace {
// A "proxy" on 127.0.0.1 that only counts the connections it gets and never answers.
class CountingListener {
  public:
    CountingListener() {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t len = sizeof a;
        if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), len) != 0 || ::listen(fd_, 8) != 0 ||
            ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
            throw std::runtime_error("listener: cannot bind");
        port_ = ntohs(a.sin_port);
        thread_ = std::thread([this] {
            while (!stop_) {
                pollfd p{fd_, POLLIN, 0};
                if (::poll(&p, 1, 20) == 1) {
                    const int c = ::accept(fd_, nullptr, nullptr);
                    if (c >= 0) ++connections_, ::close(c);
                }
            }
        });
    }
    ~CountingListener() {
        stop_ = true;
        thread_.join();
        ::close(fd_);
    }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] int connections() const { return connections_; }

  private:
    int fd_ = -1, port_ = 0;
    std::atomic<bool> stop_{false};
    std::atomic<int> connections_{0};
    std::thread thread_;
};

// Sets the variables for the life of the object and restores what was there.
class ScopedEnv {
  public:
    explicit ScopedEnv(std::vector<std::pair<std::string, std::string>> vars) {
        for (auto& [name, value] : vars) {
            const char* old = std::getenv(name.c_str());
            saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
            if (value.empty())
                ::unsetenv(name.c_str());
            else
                ::setenv(name.c_str(), value.c_str(), 1);
        }
    }
    ~ScopedEnv() {
        for (auto& [name, old] : saved_)
            old ? ::setenv(name.c_str(), old->c_str(), 1) : ::unsetenv(name.c_str());
    }

  private:
    std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};
} // namespace

TEST_CASE("key routes: loopback is decided from the literal address, never from a name's prefix",
          "[vlm][client][secrets]") {
    for (const char* host : {"127.0.0.1", "127.255.3.9", "[::1]", "localhost"}) {
        INFO(host);
        CHECK(loopback_host(host));
    }
    for (const char* host : {"127.attacker.invalid", "127.0.0.1.attacker.invalid",
                             "localhost.attacker.invalid", "128.0.0.1", "10.0.0.1", "[::2]", "127"}) {
        INFO(host);
        CHECK_FALSE(loopback_host(host));
    }
    ScopedEnv key({{"SEEGROUND_API_KEY", sgtest::kClientSentinelKey}, {"OPENAI_API_KEY", ""}});
    ChatConfig c;
    c.model = "m";
    for (const char* url : {"http://127.attacker.invalid/v1", "http://127.0.0.1.attacker.invalid/v1",
                            "http://127.0.0.1.attacker.invalid:8000/v1"}) {
        INFO(url);
        c.base_url = url;
        CHECK_THROWS_WITH(ChatClient(c), Contains("--allow-insecure-key"));
    }
    c.base_url = "http://127.0.0.5:8000/v1";
    CHECK_NOTHROW(ChatClient(c));
}

TEST_CASE("key routes: no proxy for this machine, and none for a key over plain http",
          "[vlm][client][secrets]") {
    CHECK_FALSE(proxy_allowed("http", "127.0.0.2", false));
    CHECK_FALSE(proxy_allowed("https", "[::1]", true));
    CHECK_FALSE(proxy_allowed("http", "192.0.2.10", true)); // --allow-insecure-key: still no proxy
    CHECK(proxy_allowed("http", "192.0.2.10", false));
    CHECK(proxy_allowed("https", "api.example", true)); // a CONNECT tunnel: the proxy sees no header

    CountingListener proxy;
    const std::string proxy_url = "http://127.0.0.1:" + std::to_string(proxy.port());
    ScopedEnv env({{"SEEGROUND_API_KEY", sgtest::kClientSentinelKey},
                   {"http_proxy", proxy_url},
                   {"HTTPS_PROXY", proxy_url},
                   {"ALL_PROXY", proxy_url},
                   {"no_proxy", ""},
                   {"NO_PROXY", ""}});
    // 127.0.0.2 is this machine too, but not on curl's no-proxy list of names: a proxy would get the
    // request and its Authorization header. Nothing listens there, so the direct request is refused.
    ChatConfig c;
    c.model = "m";
    c.base_url = "http://127.0.0.2:" + std::to_string(sgtest::unused_port()) + "/v1";
    c.max_attempts = 1;
    c.connect_timeout_ms = 500;
    c.request_timeout_ms = 1000;
    ChatClient client(c);
    CHECK_THROWS(client.complete(sgtest::text_request("x")));
    CHECK(proxy.connections() == 0);
}

TEST_CASE("key routes: credentials in --extra-body are redacted by one rule, at any depth",
          "[vlm][secrets]") {
    const auto in = nlohmann::json::parse(R"({"api_key": "a", "top_p": 0.5, "max_tokens": 9,
        "headers": {"Authorization": "Bearer b", "X-Trace": "Bearer c", "list": [{"client_secret": "d"}]},
        "access_token": "e", "chat_template_kwargs": {"enable_thinking": false}})");
    const auto out = without_credentials(in);
    CHECK(out["api_key"] == "[redacted]");
    CHECK(out["headers"]["Authorization"] == "[redacted]");
    CHECK(out["headers"]["X-Trace"] == "[redacted]");
    CHECK(out["headers"]["list"][0]["client_secret"] == "[redacted]");
    CHECK(out["access_token"] == "[redacted]");
    CHECK(out["top_p"] == 0.5);
    CHECK(out["max_tokens"] == 9);
    CHECK(out["chat_template_kwargs"]["enable_thinking"] == false);
}

TEST_CASE("key routes: --extra-body credentials reach the server, never the transcript or the cache",
          "[cli][vlm][secrets]") {
    using namespace sgtest::eval_cli;
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        res.set_content(sgtest::completion(stand_in_answer(req)), "application/json");
    });
    sgtest::TempDir dir("key-routes-extra");
    const QuerySet set = shipped_queries(dir.path(), 2);
    const std::string secret = "sk-SENTINEL-extra-body-5d1e";
    {
        std::ofstream f(dir.path() / "extra.json");
        f << R"({"api_key": ")" << secret << R"(", "headers": {"Authorization": "Bearer )" << secret
          << R"("}, "top_p": 0.5})";
    }
    const auto out = dir.path() / "run";
    const auto cache = dir.path() / "cache";
    const std::string args = "eval --queries " + quoted(set.queries) + " --olt " + quoted(set.olt) +
                             " --agent vlm --model test-vl --vlm-url " + server.base_url() +
                             " --size 160 --cache " + quoted(cache) + " --out " + quoted(out) +
                             " --extra-body @" + quoted(dir.path() / "extra.json");
    const auto r = test::run_cli(args);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(server.count() > 0);
    for (const auto& got : server.received()) {
        CHECK(got.json()["api_key"] == secret); // the user asked for it on the wire
        CHECK(got.json()["top_p"] == 0.5);
    }
    REQUIRE(std::filesystem::exists(out / "transcript.jsonl"));
    REQUIRE(std::filesystem::exists(cache));
    CHECK(r.output.find(secret) == std::string::npos);
    for (const auto& folder : {out, cache})
        for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
            if (!e.is_regular_file() || e.path().parent_path().filename() == "images") continue;
            INFO(e.path().string());
            CHECK(sgtest::slurp(e.path()).find(secret) == std::string::npos);
        }
    // The cache still answers the rerun: the stored key material is what the hash is taken of.
    const size_t before = server.count();
    const auto rerun =
        test::run_cli(args.substr(0, args.find(" --out ")) + " --out " + quoted(dir.path() / "run2") +
                      " --replay --extra-body @" + quoted(dir.path() / "extra.json"));
    INFO(rerun.output);
    CHECK(rerun.exit_code == 0);
    CHECK(server.count() == before);
}
