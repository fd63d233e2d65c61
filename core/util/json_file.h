#pragma once
// The one way JSON enters the project: files and text in memory are parsed here, with a nesting limit and
// size limits, and errors that name the file. nlohmann's parser does not recurse, but copying, comparing
// and dumping a value do: 200,000 nested brackets in a query line crashed `eval` long after parsing.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace sg {

// Deeper than any file the project writes or reads (the deepest, a results record, is 5 levels).
inline constexpr size_t kMaxJsonDepth = 256;
// A whole-file JSON document (ScanRefer's train split, the largest, is about 40 MB).
inline constexpr size_t kMaxJsonFileBytes = size_t(512) << 20;
// One text in memory or one JSON Lines record (a results record with a long transcript is < 1 MB).
inline constexpr size_t kMaxJsonTextBytes = size_t(64) << 20;
// A JSON Lines file read whole (results.jsonl of a long run, a query file).
inline constexpr size_t kMaxJsonLinesFileBytes = size_t(4) << 30;

// Throws sg::Error naming the file when it is not a regular file, is larger than max_bytes, is not JSON,
// or nests deeper than kMaxJsonDepth.
nlohmann::json read_json_file(const std::filesystem::path& path, size_t max_bytes = kMaxJsonFileBytes);
// JSON text already in memory, with the same checks and wording as read_json_file (`name` stands in for
// the file: "queries.jsonl:12").
nlohmann::json parse_json_text(std::string_view text, const std::string& name,
                               size_t max_bytes = kMaxJsonTextBytes);
// The same checks without an error: a discarded value (is_discarded()) when the text is not JSON, too
// deep or too large. For text that may legitimately not be JSON (a model's answer).
nlohmann::json try_parse_json(std::string_view text, size_t max_bytes = kMaxJsonTextBytes);
// The byte offset where text first nests deeper than max_depth, or npos when it never does. Brackets
// inside strings do not count; the text need not be valid JSON.
size_t json_depth_exceeded_at(std::string_view text, size_t max_depth = kMaxJsonDepth);

// Write via a temporary file and rename, so a crash never leaves a half-written file behind.
void write_text_atomic(const std::filesystem::path& path, const std::string& text);

// A value as an error message quotes it, bounded whatever the value: a number or short string as JSON,
// a long string cut to its first max_chars bytes, an array or object by its size. Every message that
// shows a value from input uses this, never dump(): a 100 MB string became a 100 MB message.
std::string json_excerpt(const nlohmann::json& value, size_t max_chars = 60);

// Typed field access: throws sg::Error "<context>.<field>: missing" / "expected <type>".
const nlohmann::json& require_field(const nlohmann::json& obj, const std::string& field,
                                    const std::string& context);
int require_int(const nlohmann::json& obj, const std::string& field, const std::string& context);
std::string require_string(const nlohmann::json& obj, const std::string& field, const std::string& context);

} // namespace sg
