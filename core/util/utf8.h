#pragma once
// Text from files, the command line and servers is bytes; JSON (and the terminal) want UTF-8. Invalid
// bytes are replaced where text enters, so every copy of a string (a query id in memory and the same id
// read back from results.jsonl) has one form.
#include <cstdint>
#include <string>
#include <string_view>

namespace sg {

[[nodiscard]] bool is_valid_utf8(std::string_view text);
// Each byte that does not start a well-formed sequence (RFC 3629: no overlongs, no surrogates, nothing
// above U+10FFFF) becomes U+FFFD; valid text comes back unchanged.
[[nodiscard]] std::string valid_utf8(std::string_view text);
// Without a leading UTF-8 byte order mark (EF BB BF), which spreadsheet exports put before a CSV header.
[[nodiscard]] std::string_view without_utf8_bom(std::string_view text);
// Appends one code point (at most U+10FFFF; the caller checks) as UTF-8.
void append_utf8(std::string& out, uint32_t code_point);

} // namespace sg
