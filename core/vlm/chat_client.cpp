#include "vlm/chat_client.h"

#include "vlm/retry.h"

#include <curl/curl.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <random>
#include <thread>

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string env_value(const std::string& name) {
    if (name.empty()) return {};
    const char* v = std::getenv(name.c_str());
    return v ? std::string(v) : std::string();
}

void init_curl_once() {
    static std::once_flag once;
    std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

struct Sink {
    std::string* body;
    size_t limit;
    bool too_large = false;
};

size_t on_body(char* data, size_t size, size_t count, void* user) {
    auto* sink = static_cast<Sink*>(user);
    const size_t n = size * count;
    // Returning less than n makes curl abort the transfer, so a runaway body never reaches memory.
    if (sink->body->size() + n > sink->limit) {
        sink->too_large = true;
        return 0;
    }
    sink->body->append(data, n);
    return n;
}

size_t on_header(char* data, size_t size, size_t count, void* user) {
    auto* retry_after = static_cast<std::string*>(user);
    const std::string line(data, size * count);
    if (line.rfind("HTTP/", 0) == 0) retry_after->clear(); // a new response (after 100 Continue)
    const std::string name = "retry-after:";
    if (line.size() > name.size()) {
        bool match = true;
        for (size_t i = 0; i < name.size() && match; ++i)
            match = std::tolower(static_cast<unsigned char>(line[i])) == name[i];
        if (match) *retry_after = line.substr(name.size());
    }
    return size * count;
}

// The server's own words for a failed status, short enough for an error message.
std::string server_message(const std::string& body) {
    try {
        const auto j = nlohmann::json::parse(body);
        if (j.is_object()) {
            if (j.contains("error")) {
                const auto& e = j["error"];
                if (e.is_string()) return e.get<std::string>();
                if (e.is_object() && e.contains("message") && e["message"].is_string())
                    return e["message"].get<std::string>();
            }
            for (const char* key : {"message", "detail"})
                if (j.contains(key) && j[key].is_string()) return j[key].get<std::string>();
        }
    } catch (const nlohmann::json::exception&) {
    }
    std::string text = body.substr(0, 300);
    for (char& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return body.size() > 300 ? text + "..." : text;
}

double unit_random() {
    thread_local std::mt19937 rng{std::random_device{}()};
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

} // namespace

std::string ChatConfig::endpoint() const {
    std::string base = base_url;
    while (!base.empty() && base.back() == '/')
        base.pop_back();
    return base + "/chat/completions";
}

struct ChatClient::Transfer {
    CURLcode code = CURLE_OK;
    long status = 0;
    std::string body;
    std::string retry_after;
    std::string curl_error;
    bool too_large = false;
    double latency_ms = 0.0;
};

ChatClient::ChatClient(ChatConfig config) : config_(std::move(config)) {
    init_curl_once();
    api_key_ = env_value(config_.api_key_env);
    if (api_key_.empty()) api_key_ = env_value("OPENAI_API_KEY");
    if (config_.max_attempts < 1) config_.max_attempts = 1;
}

ChatClient::~ChatClient() {
    for (void* h : idle_handles_)
        curl_easy_cleanup(static_cast<CURL*>(h));
}

std::string ChatClient::describe() const {
    return "chat request to " + config_.endpoint() + " (model " + config_.model + ")";
}

std::string ChatClient::redact(std::string text) const {
    // Short values (vLLM's customary "EMPTY") are no secret, and scrubbing them would mangle answers.
    if (api_key_.size() < 8) return text;
    for (size_t at = text.find(api_key_); at != std::string::npos; at = text.find(api_key_, at))
        text.replace(at, api_key_.size(), "[redacted]");
    return text;
}

nlohmann::json ChatClient::parameters() const {
    nlohmann::json p = {{"temperature", config_.temperature}};
    if (config_.max_tokens > 0) p["max_tokens"] = config_.max_tokens;
    if (config_.seed) p["seed"] = *config_.seed;
    for (const auto& [k, v] : config_.extra_params.items())
        p[k] = v;
    return p;
}

nlohmann::json ChatClient::request_body(const ChatRequest& request) const {
    nlohmann::json body = parameters();
    body["model"] = config_.model;
    body["messages"] = messages_to_json(request.messages, ImageJson::Inline);
    body["stream"] = false;
    return body;
}

void* ChatClient::take_handle() {
    {
        std::lock_guard lock(handles_mutex_);
        if (!idle_handles_.empty()) {
            void* h = idle_handles_.back();
            idle_handles_.pop_back();
            return h;
        }
    }
    CURL* h = curl_easy_init();
    if (!h) throw Error(describe(), "curl_easy_init failed");
    return h;
}

void ChatClient::return_handle(void* handle) {
    std::lock_guard lock(handles_mutex_);
    idle_handles_.push_back(handle);
}

ChatClient::Transfer ChatClient::perform(const std::string& body) {
    Transfer t;
    CURL* h = static_cast<CURL*>(take_handle());
    curl_easy_reset(h); // options go, the connection cache stays
    char errbuf[CURL_ERROR_SIZE] = {0};
    Sink sink{&t.body, config_.max_response_bytes};
    const std::string url = config_.endpoint();
    curl_slist* headers = nullptr;
    headers = curl_slist_append(headers, "Content-Type: application/json");
    headers = curl_slist_append(headers, "Expect:"); // no 100-continue round trip for large images
    if (!api_key_.empty())
        headers = curl_slist_append(headers, ("Authorization: Bearer " + api_key_).c_str());
    // Local servers never go through a proxy, whatever the environment says about other hosts.
    std::string no_proxy = env_value("no_proxy");
    if (no_proxy.empty()) no_proxy = env_value("NO_PROXY");
    no_proxy += (no_proxy.empty() ? "" : ",") + std::string("localhost,127.0.0.1,::1");

    curl_easy_setopt(h, CURLOPT_URL, url.c_str());
    curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L); // signals and threads do not mix
    curl_easy_setopt(h, CURLOPT_NOPROXY, no_proxy.c_str());
    curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(h, CURLOPT_POST, 1L);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, curl_off_t(body.size()));
    curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS, config_.connect_timeout_ms);
    curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, config_.request_timeout_ms);
    // No Accept-Encoding: answers are a few KB, and uncompressed the size limit bounds what is on the
    // wire and in memory alike (no decompression bombs to think about).
    curl_easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, curl_off_t(config_.max_response_bytes));
    curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(h, CURLOPT_WRITEDATA, &sink);
    curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(h, CURLOPT_HEADERDATA, &t.retry_after);
    curl_easy_setopt(h, CURLOPT_ERRORBUFFER, errbuf);

    const auto t0 = Clock::now();
    t.code = curl_easy_perform(h);
    t.latency_ms = ms_since(t0);
    curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &t.status);
    t.too_large = sink.too_large || t.code == CURLE_FILESIZE_EXCEEDED;
    t.curl_error = errbuf[0] ? errbuf : curl_easy_strerror(t.code);
    curl_easy_setopt(h, CURLOPT_ERRORBUFFER, nullptr);
    curl_slist_free_all(headers);
    // After a failed transfer the connection may still be open with a server streaming into it (an
    // aborted oversized body); only cleanup guarantees it is closed rather than parked for reuse.
    if (t.code == CURLE_OK)
        return_handle(h);
    else
        curl_easy_cleanup(h);
    return t;
}

ChatResponse ChatClient::complete(const ChatRequest& request) {
    const std::string body = request_body(request).dump();
    const auto t0 = Clock::now();
    std::vector<AttemptRecord> attempts;
    double wait_ms = 0.0;
    for (int attempt = 1;; ++attempt) {
        if (wait_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(wait_ms));
        Transfer t = perform(body);
        AttemptRecord record{int(t.status), "", t.latency_ms, wait_ms};
        bool retry = false;
        if (t.too_large) {
            // Not retried: the same request would produce the same oversized answer.
            record.error = "response larger than max_response_bytes (" +
                           std::to_string(config_.max_response_bytes) + " bytes); transfer aborted";
        } else if (t.code != CURLE_OK) {
            record.http_status = 0;
            record.error = redact(t.curl_error);
            retry = true; // refused, reset, timed out, cut short: all worth another try
        } else if (t.status < 200 || t.status > 299) {
            record.error = "HTTP " + std::to_string(t.status) + ": " + redact(server_message(t.body));
            retry = retryable_http_status(t.status);
        } else {
            try {
                ChatResponse r = parse_completion_body(t.body);
                // Every server-controlled string, not just the answer: they all reach the cache and the
                // transcript, and a server that echoes the key into "model" would otherwise leak it.
                r.text = redact(r.text);
                r.model = redact(r.model);
                r.finish_reason = redact(r.finish_reason);
                attempts.push_back(record);
                r.attempts = std::move(attempts);
                r.latency_ms = ms_since(t0);
                return r;
            } catch (const Error& e) {
                record.error = redact(e.what());
            }
        }
        attempts.push_back(record);
        if (!retry || attempt >= config_.max_attempts) {
            const std::string summary =
                " (" + std::to_string(attempt) + (attempt == 1 ? " attempt)" : " attempts)");
            throw ChatError(describe(), record.error + summary, std::move(attempts));
        }
        const auto retry_after = parse_retry_after_ms(t.retry_after, std::time(nullptr));
        wait_ms = retry_after ? std::min(*retry_after, double(config_.retry_after_max_ms))
                              : backoff_delay_ms(attempt, config_.backoff_base_ms, config_.backoff_max_ms,
                                                 unit_random());
    }
}

} // namespace sg
