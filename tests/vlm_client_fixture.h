#pragma once
// Shared set-up of the chat client tests: a client configured for a scripted local server with timeouts
// and backoff small enough to keep the suite fast.
#include "vlm/chat_client.h"
#include "vlm_test_server.h"

namespace sgtest {

inline const char* kClientSentinelKey = "sk-SENTINEL-4f1c9a7e-do-not-leak";

inline sg::ChatConfig fast_config(const TestServer& server) {
    sg::ChatConfig c;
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

inline sg::ChatRequest text_request(const std::string& text) {
    return {{sg::ChatMessage::text("system", "You are terse."), sg::ChatMessage::text("user", text)}};
}

inline double gap_ms(const Received& a, const Received& b) {
    return std::chrono::duration<double, std::milli>(b.at - a.at).count();
}

} // namespace sgtest
