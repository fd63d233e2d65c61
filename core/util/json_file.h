#pragma once
// Reading JSON files with errors that name the file and, for parse errors, the byte offset.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace sg {

nlohmann::json read_json_file(const std::filesystem::path& path);
// JSON text already in memory, with the same error wording as read_json_file (`name` stands in for the
// file).
nlohmann::json parse_json_text(std::string_view text, const std::string& name);
// Write via a temporary file and rename, so a crash never leaves a half-written file behind.
void write_text_atomic(const std::filesystem::path& path, const std::string& text);

// Typed field access: throws sg::Error "<context>.<field>: missing" / "expected <type>".
const nlohmann::json& require_field(const nlohmann::json& obj, const std::string& field,
                                    const std::string& context);
int require_int(const nlohmann::json& obj, const std::string& field, const std::string& context);
std::string require_string(const nlohmann::json& obj, const std::string& field, const std::string& context);

} // namespace sg
