#pragma once
// A client for OpenAI-compatible chat completions (vLLM, llama.cpp server, OpenAI itself) over libcurl,
// with bounded retries, spread over replicas of one model. The API key is read from the environment and
// only ever placed in the Authorization header: errors, responses and everything derived from them have
// it scrubbed.
#include "util/error.h"
#include "vlm/chat_message.h"
#include "vlm/endpoint_set.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sg {

struct ChatConfig {
    // http or https only; a full .../chat/completions URL is taken as its base.
    std::string base_url = "http://127.0.0.1:8000/v1";
    std::vector<std::string> replica_urls;    // more base URLs serving the same model (cache keys: base_url)
    size_t endpoint_limit = 0;                // requests in flight per endpoint; 0: no limit
    long rest_ms = 2000, rest_max_ms = 30000; // an endpoint that fails or answers 5xx is skipped this long
    std::string model;
    // Variable holding the key. OPENAI_API_KEY is tried when it is unset, but only for https URLs (or
    // when named here). No key: no Authorization header.
    std::string api_key_env = "SEEGROUND_API_KEY";
    // A key over plain http to a host other than this machine is refused unless this is set.
    bool allow_insecure_key = false;
    std::optional<double> temperature = 0.0; // nullopt: leave it to the server
    int max_tokens = 512;                    // 0: leave it to the server
    std::optional<int64_t> seed;
    nlohmann::json extra_params = nlohmann::json::object(); // merged into the body (e.g. top_p)
    long connect_timeout_ms = 5000;
    long request_timeout_ms = 120000; // per attempt, whole transfer
    int max_attempts = 4;
    long backoff_base_ms = 500; // attempt k waits about base * 2^(k-1), jittered, capped at backoff_max_ms
    long backoff_max_ms = 8000;
    long retry_after_max_ms = 30000; // a server's Retry-After is honoured up to this
    size_t max_response_bytes = size_t(16) << 20;
    // Set (by Ctrl-C): requests in flight are aborted and waiting ones fail at once.
    const std::atomic<bool>* cancel = nullptr;

    [[nodiscard]] std::string endpoint() const;               // {base_url}/chat/completions
    [[nodiscard]] std::vector<std::string> endpoints() const; // base_url's, then the replicas'
};

// {base}/chat/completions, for a base given with or without a trailing slash or the path itself.
std::string chat_endpoint(std::string base_url);

// This machine by its literal address: "localhost", [::1] or an IPv4 literal in 127.0.0.0/8 (a URL's
// host as curl gives it). Only there may a key go over plain http without --allow-insecure-key.
bool loopback_host(const std::string& host);
// Whether a request may go through the environment's proxy: never to this machine, and never with the
// key over plain http (the proxy would read the Authorization header).
bool proxy_allowed(const std::string& scheme, const std::string& host, bool sends_key);

// Failure after the last attempt; still an sg::Error, carrying what each attempt saw.
class ChatError : public Error {
  public:
    ChatError(const std::string& context, const std::string& message, std::vector<AttemptRecord> attempts)
        : Error(context, message), attempts_(std::move(attempts)) {}
    [[nodiscard]] const std::vector<AttemptRecord>& attempts() const { return attempts_; }

  private:
    std::vector<AttemptRecord> attempts_;
};

class ChatClient {
  public:
    explicit ChatClient(ChatConfig config);
    ~ChatClient();
    ChatClient(const ChatClient&) = delete;
    ChatClient& operator=(const ChatClient&) = delete;

    // Thread-safe. Retries connection errors, timeouts, 429 and 5xx (on another replica when there is
    // one); throws ChatError otherwise, when the attempts run out, or when cancelled.
    ChatResponse complete(const ChatRequest& request);

    // The JSON body sent for a request (images inline, never the key).
    [[nodiscard]] nlohmann::json request_body(const ChatRequest& request) const;
    // Generation parameters as they enter the body and the cache key (request: its own max_tokens).
    [[nodiscard]] nlohmann::json parameters() const;
    [[nodiscard]] nlohmann::json parameters(const ChatRequest& request) const;
    [[nodiscard]] EndpointSet& endpoints() { return *endpoints_; }
    [[nodiscard]] const ChatConfig& config() const { return config_; }
    [[nodiscard]] bool has_api_key() const { return !api_key_.empty(); }
    // Replaces the key wherever it occurs (servers like to echo it in 401 messages).
    [[nodiscard]] std::string redact(std::string text) const;
    // "chat request to <url>, model <m>": the context of every error.
    [[nodiscard]] std::string describe() const;

  private:
    struct Transfer;
    Transfer perform(const std::string& url, const std::string& body);
    void* take_handle();
    void return_handle(void* handle);

    ChatConfig config_;
    std::string api_key_;
    std::unique_ptr<EndpointSet> endpoints_;
    std::set<std::string> direct_endpoints_; // never through a proxy (see proxy_allowed)
    std::mutex handles_mutex_;
    std::vector<void*> idle_handles_; // reused so keep-alive connections survive between calls
};

} // namespace sg
