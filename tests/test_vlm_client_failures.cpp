// What a real server's failures look like to the user: the server's own message from an error body,
// a 404 that names the URL and suggests the /v1 base, Latin-1 error pages, URLs that are not
// http(s), keys kept to where they belong, Ctrl-C aborting a request in flight, and parameters left out
// or added by the user.
#include "vlm_client_fixture.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <thread>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::completion;
using sgtest::fast_config;
using sgtest::kClientSentinelKey;
using sgtest::TestServer;
using sgtest::text_request;

namespace {
// Runs f with the key variables set as given (empty: unset) and restores the environment after.
template <class F> void with_keys(const char* seeground, const char* openai, F f) {
    auto set = [](const char* name, const char* value) {
        if (value && *value)
            ::setenv(name, value, 1);
        else
            ::unsetenv(name);
    };
    set("SEEGROUND_API_KEY", seeground);
    set("OPENAI_API_KEY", openai);
    f();
    set("SEEGROUND_API_KEY", nullptr);
    set("OPENAI_API_KEY", nullptr);
}

std::string error_of(ChatClient& client) {
    try {
        client.complete(text_request("x"));
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}
} // namespace

TEST_CASE("chat client: an HTTP 200 error body shows the server's message", "[vlm][client][failures]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(R"({"error": {"message": "The model `gpt-x` does not exist", "code": 404}})",
                        "application/json");
    });
    ChatClient client(fast_config(server));
    const std::string e = error_of(client);
    CHECK_THAT(e, Contains("The model `gpt-x` does not exist"));
    CHECK(e.find("no choices") == std::string::npos);
    CHECK(server.count() == 1);
}

TEST_CASE("chat client: a 404 names the URL and suggests the /v1 base - the full path is accepted",
          "[vlm][client][failures]") {
    TestServer server([](const auto&, auto& res, int) {
        res.set_content(completion("Predicted ID: 1"), "application/json");
    });
    auto config = fast_config(server);
    const std::string root = "http://127.0.0.1:" + std::to_string(server.port());
    config.base_url = root; // without /v1: the test server, like vLLM, answers 404
    ChatClient bare(config);
    const std::string e = error_of(bare);
    CHECK_THAT(e, Contains("HTTP 404") && Contains("(" + root + "/chat/completions)") && Contains("/v1"));

    config.base_url = root + "/v1/chat/completions/";
    ChatClient full(config);
    CHECK(full.complete(text_request("x")).text == "Predicted ID: 1");
    CHECK(server.received().back().path == "/v1/chat/completions");
}

TEST_CASE("chat client: a Latin-1 error page becomes valid UTF-8 in the error", "[vlm][client][failures]") {
    TestServer server([](const auto&, auto& res, int) {
        res.status = 400;
        res.set_content(std::string("Requ\xEAte invalide: \xE9l\xE9ment manquant"),
                        "text/plain; charset=latin1");
    });
    ChatClient client(fast_config(server));
    const std::string e = error_of(client);
    CHECK_THAT(e, Contains("HTTP 400") && Contains("invalide") && Contains("\xEF\xBF\xBD"));
    // Valid UTF-8: the default (strict) dump would throw on a single stray byte.
    CHECK_NOTHROW(nlohmann::json(e).dump());
}

TEST_CASE("chat client: only http and https URLs are accepted", "[vlm][client][failures]") {
    ChatConfig c;
    c.model = "m";
    for (const char* url : {"file:///etc/hostname?", "ftp://127.0.0.1/v1", "127.0.0.1:8000/v1",
                            "gopher://localhost/", "http://"}) {
        INFO(url);
        c.base_url = url;
        CHECK_THROWS_WITH(ChatClient(c),
                          Contains("--vlm-url") && (Contains("http://") || Contains("no host")));
    }
    c.base_url = "https://api.example.com/v1";
    CHECK_NOTHROW(ChatClient(c));
}

TEST_CASE("chat client: OPENAI_API_KEY goes to https only, or when named", "[vlm][client][secrets]") {
    TestServer server(
        [](const auto&, auto& res, int) { res.set_content(completion("ok"), "application/json"); });
    with_keys(nullptr, kClientSentinelKey, [&] {
        ChatClient local(fast_config(server)); // plain http, not OpenAI: the key stays home
        CHECK_FALSE(local.has_api_key());
        local.complete(text_request("x"));
        CHECK(server.received().back().headers.count("Authorization") == 0);

        auto named = fast_config(server);
        named.api_key_env = "OPENAI_API_KEY";
        ChatClient asked(named);
        CHECK(asked.has_api_key());
        asked.complete(text_request("x"));
        CHECK(server.received().back().headers.find("Authorization")->second ==
              std::string("Bearer ") + kClientSentinelKey);

        ChatConfig https;
        https.base_url = "https://api.openai.com/v1";
        https.model = "gpt-4o";
        CHECK(ChatClient(https).has_api_key());
    });
}

TEST_CASE("chat client: no key over plain http to another host without --allow-insecure-key",
          "[vlm][client][secrets]") {
    with_keys(kClientSentinelKey, nullptr, [&] {
        ChatConfig c;
        c.model = "m";
        c.base_url = "http://192.0.2.10:8000/v1"; // TEST-NET-1: never contacted
        try {
            ChatClient refused(c);
            FAIL("expected a refusal");
        } catch (const Error& e) {
            CHECK_THAT(e.what(), Contains("--allow-insecure-key") && Contains("192.0.2.10") &&
                                     Contains("SEEGROUND_API_KEY"));
            CHECK(std::string(e.what()).find(kClientSentinelKey) == std::string::npos);
        }
        c.replica_urls = {"https://a.example/v1"};
        c.base_url = "https://b.example/v1";
        CHECK_NOTHROW(ChatClient(c));
        c.replica_urls = {"http://192.0.2.10:8000/v1"}; // a replica counts as much as the first URL
        CHECK_THROWS_WITH(ChatClient(c), Contains("--allow-insecure-key"));
        c.allow_insecure_key = true;
        CHECK(ChatClient(c).has_api_key());
        c.allow_insecure_key = false;
        c.replica_urls.clear();
        c.base_url = "http://localhost:8000/v1"; // this machine: no wire to listen on
        CHECK_NOTHROW(ChatClient(c));
    });
}

TEST_CASE("chat client: cancelling aborts a request in flight at once", "[vlm][client][failures]") {
    TestServer* self = nullptr;
    TestServer server([&](const auto&, auto& res, int) {
        self->wait(std::chrono::seconds(20));
        res.set_content(completion("late"), "application/json");
    });
    self = &server;
    std::atomic<bool> cancel{false};
    auto config = fast_config(server);
    config.request_timeout_ms = 60000;
    config.cancel = &cancel;
    ChatClient client(config);
    std::thread interrupt([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancel = true;
    });
    const auto t0 = std::chrono::steady_clock::now();
    std::string e;
    try {
        client.complete(text_request("x"));
    } catch (const ChatError& error) {
        e = error.what();
        CHECK(error.attempts().size() == 1);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    interrupt.join();
    CHECK_THAT(e, Contains("cancelled"));
    CHECK(s < 2.0);
    // Already cancelled: nothing more is sent.
    const size_t sent = server.count();
    CHECK_THROWS_WITH(client.complete(text_request("y")), Contains("cancelled"));
    CHECK(server.count() == sent);
}

TEST_CASE("chat client: temperature and max_tokens can be left out and extra fields go in every body",
          "[vlm][client]") {
    TestServer server(
        [](const auto&, auto& res, int) { res.set_content(completion("ok"), "application/json"); });
    auto config = fast_config(server);
    config.temperature.reset();
    config.max_tokens = 0;
    config.extra_params = {{"max_completion_tokens", 900},
                           {"top_p", 0.5},
                           {"chat_template_kwargs", {{"enable_thinking", false}}}};
    ChatClient client(config);
    client.complete(text_request("a"));
    client.complete(text_request("b"));
    for (const auto& got : server.received()) {
        const auto body = got.json();
        CHECK_FALSE(body.contains("temperature"));
        CHECK_FALSE(body.contains("max_tokens"));
        CHECK(body["max_completion_tokens"] == 900);
        CHECK(body["top_p"] == 0.5);
        CHECK(body["chat_template_kwargs"]["enable_thinking"] == false);
        CHECK(body["model"] == "test-model"); // the extra fields add, they never replace these
    }
}
