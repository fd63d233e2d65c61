#pragma once
// A client for OpenAI-compatible chat completions (vLLM, llama.cpp server, OpenAI itself) over libcurl,
// with bounded retries. The API key is read from the environment and only ever placed in the
// Authorization header: errors, responses and everything derived from them have it scrubbed.
#include "util/error.h"
#include "vlm/chat_message.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace sg {

struct ChatConfig {
    std::string base_url = "http://127.0.0.1:8000/v1";
    std::string model;
    // Variable holding the key; OPENAI_API_KEY is tried when it is unset. No key: no Authorization header.
    std::string api_key_env = "SEEGROUND_API_KEY";
    double temperature = 0.0;
    int max_tokens = 512; // 0: leave it to the server
    std::optional<int64_t> seed;
    nlohmann::json extra_params = nlohmann::json::object(); // merged into the body (e.g. top_p)
    long connect_timeout_ms = 5000;
    long request_timeout_ms = 120000; // per attempt, whole transfer
    int max_attempts = 4;
    long backoff_base_ms = 500; // attempt k waits about base * 2^(k-1), jittered, capped at backoff_max_ms
    long backoff_max_ms = 8000;
    long retry_after_max_ms = 30000; // a server's Retry-After is honoured up to this
    size_t max_response_bytes = size_t(16) << 20;

    [[nodiscard]] std::string endpoint() const; // {base_url}/chat/completions
};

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

    // Thread-safe. Retries connection errors, timeouts, 429 and 5xx; throws ChatError otherwise or when
    // the attempts run out.
    ChatResponse complete(const ChatRequest& request);

    // The JSON body sent for a request (images inline, never the key).
    [[nodiscard]] nlohmann::json request_body(const ChatRequest& request) const;
    // Generation parameters as they enter the body and the cache key.
    [[nodiscard]] nlohmann::json parameters() const;
    [[nodiscard]] const ChatConfig& config() const { return config_; }
    [[nodiscard]] bool has_api_key() const { return !api_key_.empty(); }
    // Replaces the key wherever it occurs (servers like to echo it in 401 messages).
    [[nodiscard]] std::string redact(std::string text) const;
    // "chat request to <url> (model <m>)": the context of every error.
    [[nodiscard]] std::string describe() const;

  private:
    struct Transfer;
    Transfer perform(const std::string& body);
    void* take_handle();
    void return_handle(void* handle);

    ChatConfig config_;
    std::string api_key_;
    std::mutex handles_mutex_;
    std::vector<void*> idle_handles_; // reused so keep-alive connections survive between calls
};

} // namespace sg
