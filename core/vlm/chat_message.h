#pragma once
// What a chat request and its answer are made of, in the shape of the OpenAI chat-completions API.
// Images are encoded once, up front, so the bytes sent, the cache key and the transcript all agree.
#include "image/image.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg {

enum class ImageFormat { Png, Jpeg };

struct ImageEncoding {
    ImageFormat format = ImageFormat::Png;
    int jpeg_quality = 90;
    int max_side = 0; // downscale (keeping the aspect ratio) so the longer side fits; 0 = send as is
    // The media type the data URL names; empty: the image's own (image/png). The release profile's is
    // "image", as the release's encode_img writes it (data:image;base64,...).
    std::string url_media_type;
};

struct EncodedImage {
    std::vector<uint8_t> bytes;
    std::string mime;           // image/png or image/jpeg
    std::string url_media_type; // what the data URL says; empty: mime
    int width = 0;
    int height = 0;
    std::string sha256; // of bytes: names the image in cache keys and transcripts
};

EncodedImage encode_prompt_image(const ImageRgb& image, const ImageEncoding& encoding);

// A text part when image is null, an image part otherwise.
struct ContentPart {
    std::string text;
    std::shared_ptr<const EncodedImage> image; // shared: a corrective turn resends the same bytes
};

struct ChatMessage {
    std::string role; // system, user or assistant
    std::vector<ContentPart> content;
    static ChatMessage text(std::string role, std::string text);
};

struct ChatRequest {
    std::vector<ChatMessage> messages;
    std::optional<int> max_tokens{}; // overrides the client's budget (a retry after a cut-off answer)
};

struct TokenUsage {
    int64_t prompt = 0;
    int64_t completion = 0;
    int64_t total = 0;
};

struct AttemptRecord {
    int http_status = 0; // 0 when no HTTP response arrived (refused, timed out, dropped)
    std::string error;   // empty for the attempt that succeeded
    double latency_ms = 0.0;
    double wait_before_ms = 0.0; // backoff or Retry-After slept before this attempt
    std::string endpoint{};      // the URL this attempt went to
};

struct ChatResponse {
    std::string text;      // message.content as sent, <think> blocks included
    std::string reasoning; // a separate reasoning_content (or reasoning) field; never read for the answer
    std::string finish_reason;
    std::string model; // as the server names it
    TokenUsage usage;
    double latency_ms = 0.0;             // the whole call: attempts and waits
    std::vector<AttemptRecord> attempts; // empty for a cache hit
    bool cache_hit = false;
};

// Inline: images as base64 data URLs, for the wire. Reference: images as {"image_sha256": ...},
// for cache keys and transcripts, which must stay small and must not depend on base64 details.
enum class ImageJson { Inline, Reference };
nlohmann::json messages_to_json(const std::vector<ChatMessage>& messages, ImageJson images);
// Readable prompt for Exchange::request: roles as headings, images as one-line references.
std::string messages_to_text(const std::vector<ChatMessage>& messages);

nlohmann::json to_json(const TokenUsage& usage);
nlohmann::json to_json(const AttemptRecord& attempt);
nlohmann::json to_json(const ChatResponse& response);
// Inverse of to_json(ChatResponse); throws sg::Error on a wrong shape.
ChatResponse chat_response_from_json(const nlohmann::json& json);

// Reads an OpenAI chat-completions body: text of choices[0].message.content (a string or an array of
// text parts), reasoning, finish reason and usage. Throws sg::Error when there is no choice to read,
// with the server's own message when the body is an {"error": ...} object.
ChatResponse parse_completion_body(const std::string& body);
// The message of an OpenAI-style error body ({"error": {"message": ...}}, {"error": "..."},
// {"detail": ...}); empty when there is none.
std::string error_body_message(const nlohmann::json& body);
// Text with every invalid UTF-8 byte replaced by U+FFFD (a Latin-1 error page, a token cut mid-character).
std::string valid_utf8(const std::string& text);

} // namespace sg
