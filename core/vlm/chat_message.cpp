#include "vlm/chat_message.h"

#include "util/base64.h"
#include "util/error.h"
#include "util/json_file.h"
#include "util/sha256.h"

#include <algorithm>
#include <cmath>

namespace sg {

EncodedImage encode_prompt_image(const ImageRgb& image, const ImageEncoding& encoding) {
    if (image.empty() || image.width <= 0 || image.height <= 0) throw Error("prompt image", "image is empty");
    const ImageRgb* source = &image;
    ImageRgb scaled;
    const int longest = std::max(image.width, image.height);
    if (encoding.max_side > 0 && longest > encoding.max_side) {
        const double s = double(encoding.max_side) / longest;
        scaled = resize(image, std::max(1, int(std::lround(image.width * s))),
                        std::max(1, int(std::lround(image.height * s))));
        source = &scaled;
    }
    EncodedImage out;
    out.width = source->width;
    out.height = source->height;
    if (encoding.format == ImageFormat::Jpeg) {
        out.bytes = encode_jpeg(*source, encoding.jpeg_quality);
        out.mime = "image/jpeg";
    } else {
        out.bytes = encode_png(*source);
        out.mime = "image/png";
    }
    out.sha256 = sha256_hex(out.bytes);
    out.url_media_type = encoding.url_media_type;
    return out;
}

ChatMessage ChatMessage::text(std::string role, std::string text) {
    ChatMessage m;
    m.role = std::move(role);
    m.content.push_back(ContentPart{std::move(text), nullptr});
    return m;
}

nlohmann::json messages_to_json(const std::vector<ChatMessage>& messages, ImageJson images) {
    auto out = nlohmann::json::array();
    for (const auto& m : messages) {
        auto parts = nlohmann::json::array();
        for (const auto& p : m.content) {
            if (!p.image) {
                parts.push_back({{"type", "text"}, {"text", p.text}});
            } else if (images == ImageJson::Inline) {
                const std::string& type =
                    p.image->url_media_type.empty() ? p.image->mime : p.image->url_media_type;
                const std::string url = "data:" + type + ";base64," + base64_encode(p.image->bytes);
                parts.push_back({{"type", "image_url"}, {"image_url", {{"url", url}}}});
            } else {
                nlohmann::json ref = {{"image_sha256", p.image->sha256},
                                      {"mime", p.image->mime},
                                      {"width", p.image->width},
                                      {"height", p.image->height}};
                // Only when set, so the cache keys of every run without it stay as they were.
                if (!p.image->url_media_type.empty()) ref["url_media_type"] = p.image->url_media_type;
                parts.push_back({{"type", "image_url"}, {"image_url", ref}});
            }
        }
        // System and assistant turns go as plain strings: some OpenAI-compatible servers reject part
        // arrays there. User turns always carry parts, text and images alike.
        const bool text_only = std::none_of(m.content.begin(), m.content.end(),
                                            [](const ContentPart& p) { return p.image != nullptr; });
        if (m.role != "user" && text_only) {
            std::string joined;
            for (const auto& p : m.content)
                joined += (joined.empty() ? "" : "\n") + p.text;
            out.push_back({{"role", m.role}, {"content", joined}});
        } else {
            out.push_back({{"role", m.role}, {"content", parts}});
        }
    }
    return out;
}

std::string messages_to_text(const std::vector<ChatMessage>& messages) {
    std::string out;
    for (const auto& m : messages) {
        if (!out.empty()) out += "\n\n";
        out += "[" + m.role + "]\n";
        bool first = true;
        for (const auto& p : m.content) {
            if (!first) out += "\n";
            first = false;
            if (p.image)
                out += "<image sha256=" + p.image->sha256 + " " + std::to_string(p.image->width) + "x" +
                       std::to_string(p.image->height) + " " + p.image->mime + ">";
            else
                out += p.text;
        }
    }
    return out;
}

nlohmann::json to_json(const TokenUsage& usage) {
    return {{"prompt", usage.prompt}, {"completion", usage.completion}, {"total", usage.total}};
}

nlohmann::json to_json(const AttemptRecord& attempt) {
    nlohmann::json j = {{"http_status", attempt.http_status},
                        {"latency_ms", attempt.latency_ms},
                        {"wait_before_ms", attempt.wait_before_ms}};
    if (!attempt.error.empty()) j["error"] = attempt.error;
    if (!attempt.endpoint.empty()) j["endpoint"] = attempt.endpoint;
    return j;
}

nlohmann::json to_json(const ChatResponse& response) {
    auto attempts = nlohmann::json::array();
    for (const auto& a : response.attempts)
        attempts.push_back(to_json(a));
    return {{"text", response.text},
            {"reasoning", response.reasoning},
            {"finish_reason", response.finish_reason},
            {"model", response.model},
            {"usage", to_json(response.usage)},
            {"latency_ms", response.latency_ms},
            {"attempts", attempts},
            {"cache_hit", response.cache_hit}};
}

ChatResponse chat_response_from_json(const nlohmann::json& json) {
    try {
        ChatResponse r;
        r.text = json.at("text").get<std::string>();
        r.reasoning = json.value("reasoning", "");
        r.finish_reason = json.value("finish_reason", "");
        r.model = json.value("model", "");
        const auto& u = json.at("usage");
        r.usage = {u.at("prompt").get<int64_t>(), u.at("completion").get<int64_t>(),
                   u.at("total").get<int64_t>()};
        r.latency_ms = json.value("latency_ms", 0.0);
        for (const auto& a : json.value("attempts", nlohmann::json::array()))
            r.attempts.push_back({a.value("http_status", 0), a.value("error", ""), a.value("latency_ms", 0.0),
                                  a.value("wait_before_ms", 0.0), a.value("endpoint", "")});
        r.cache_hit = json.value("cache_hit", false);
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw Error("chat response", std::string("unexpected shape: ") + e.what());
    }
}

std::string error_body_message(const nlohmann::json& j) {
    if (j.is_object()) {
        if (j.contains("error")) {
            const auto& e = j["error"];
            if (e.is_string()) return e.get<std::string>();
            if (e.is_object() && e.contains("message") && e["message"].is_string())
                return e["message"].get<std::string>();
            if (!e.is_null()) return e.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        }
        for (const char* key : {"message", "detail"})
            if (j.contains(key) && j[key].is_string()) return j[key].get<std::string>();
    }
    return {};
}

std::string valid_utf8(const std::string& text) {
    // nlohmann's dump with `replace` substitutes U+FFFD for every invalid byte; parsing it back gives
    // the repaired text.
    const std::string quoted =
        nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return nlohmann::json::parse(quoted).get<std::string>();
}

namespace {
int64_t usage_field(const nlohmann::json& usage, const char* name) {
    auto it = usage.find(name);
    return it != usage.end() && it->is_number_integer() ? it->get<int64_t>() : 0;
}
} // namespace

ChatResponse parse_completion_body(const std::string& body) {
    // The client bounds the body's size; a server's 200,000 nested brackets are refused here.
    const nlohmann::json j = parse_json_text(body, "response body", body.size());
    if (j.is_object() && j.contains("error") && !j["error"].is_null() &&
        (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty()))
        throw Error("response body", "the server answered with an error: " + error_body_message(j));
    if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array() || j["choices"].empty())
        throw Error("response body", "no choices[0]");
    const auto& choice = j["choices"][0];
    if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object())
        throw Error("response body", "choices[0] has no message");
    ChatResponse r;
    const auto& content = choice["message"].value("content", nlohmann::json());
    if (content.is_string()) {
        r.text = content.get<std::string>();
    } else if (content.is_array()) {
        for (const auto& part : content)
            if (part.is_object() && part.value("type", "") == "text" && part.contains("text") &&
                part["text"].is_string())
                r.text += part["text"].get<std::string>();
    } else if (!content.is_null()) {
        throw Error("response body", "choices[0].message.content is neither a string nor an array");
    }
    // vLLM's reasoning parsers put the thinking here (DeepSeek's API too); newer vLLM says "reasoning".
    for (const char* key : {"reasoning_content", "reasoning"})
        if (const auto& m = choice["message"]; m.contains(key) && m[key].is_string() && r.reasoning.empty())
            r.reasoning = m[key].get<std::string>();
    if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
        r.finish_reason = choice["finish_reason"].get<std::string>();
    if (j.contains("model") && j["model"].is_string()) r.model = j["model"].get<std::string>();
    if (j.contains("usage") && j["usage"].is_object()) {
        const auto& u = j["usage"];
        r.usage.prompt = usage_field(u, "prompt_tokens");
        r.usage.completion = usage_field(u, "completion_tokens");
        r.usage.total = usage_field(u, "total_tokens");
        if (r.usage.total == 0) r.usage.total = r.usage.prompt + r.usage.completion;
    }
    return r;
}

} // namespace sg
