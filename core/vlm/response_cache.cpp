#include "vlm/response_cache.h"

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"
#include "util/sha256.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sg {

namespace {
constexpr int kFormat = 1; // bump when the key material or the entry layout changes
} // namespace

std::string to_string(CacheMode mode) {
    switch (mode) {
    case CacheMode::Normal:
        return "normal";
    case CacheMode::Off:
        return "off";
    case CacheMode::Replay:
        return "replay";
    }
    return "normal";
}

nlohmann::json cache_key_json(const ChatClient& client, const ChatRequest& request) {
    return {{"format", kFormat},
            {"endpoint", client.config().endpoint()},
            {"model", client.config().model},
            {"messages", messages_to_json(request.messages, ImageJson::Reference)},
            {"parameters", client.parameters(request)}};
}

// nlohmann::json keeps object keys sorted, so dump() is canonical for the same logical content.
std::string cache_key(const nlohmann::json& key_json) {
    return sha256_hex(key_json.dump());
}

ResponseCache::ResponseCache(std::filesystem::path dir, CacheMode mode) : dir_(std::move(dir)), mode_(mode) {}

std::filesystem::path ResponseCache::entry_path(const std::string& key) const {
    // Two-level fan-out keeps directories small over long evaluation campaigns.
    return dir_ / key.substr(0, 2) / (key + ".json");
}

std::optional<ChatResponse> ResponseCache::load(const std::string& key) const {
    std::ifstream f(entry_path(key), std::ios::binary);
    if (!f) return std::nullopt;
    std::stringstream text;
    text << f.rdbuf();
    try {
        const auto entry = parse_json_text(text.str(), entry_path(key).string());
        if (!entry.is_object() || entry.value("key", "") != key || entry.value("format", 0) != kFormat)
            return std::nullopt;
        return chat_response_from_json(entry.at("response"));
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void ResponseCache::store(const std::string& key, const nlohmann::json& key_json,
                          const ChatResponse& response) const {
    const nlohmann::json entry = {{"format", kFormat},
                                  {"key", key},
                                  {"request", key_json},
                                  {"response", to_json(response)},
                                  {"stored_unix", std::chrono::duration_cast<std::chrono::seconds>(
                                                      std::chrono::system_clock::now().time_since_epoch())
                                                      .count()}};
    try {
        write_file_atomic_shared(entry_path(key), entry.dump(1) + "\n");
    } catch (const Error& e) {
        throw e.within("response cache");
    }
}

ChatResponse ResponseCache::complete(ChatClient& client, const ChatRequest& request) const {
    return complete(client, request, [&] { return client.complete(request); });
}

ChatResponse ResponseCache::complete(ChatClient& client, const ChatRequest& request,
                                     const std::function<ChatResponse()>& send) const {
    if (mode_ == CacheMode::Off) return send();
    const auto key_json = cache_key_json(client, request);
    const auto key = cache_key(key_json);
    const auto t0 = std::chrono::steady_clock::now();
    if (auto hit = load(key)) {
        hit->cache_hit = true;
        hit->attempts.clear();
        hit->latency_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return *hit;
    }
    if (mode_ == CacheMode::Replay)
        throw Error("response cache " + dir_.string(),
                    "replay mode: no entry for key " + key + " (" + client.describe() + ")");
    ChatResponse fresh = send();
    store(key, key_json, fresh);
    return fresh;
}

std::filesystem::path default_cache_dir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return std::filesystem::path(x) / "seeground" / "vlm";
    if (const char* h = std::getenv("HOME"); h && *h)
        return std::filesystem::path(h) / ".cache" / "seeground" / "vlm";
    return ".cache/seeground/vlm";
}

} // namespace sg
