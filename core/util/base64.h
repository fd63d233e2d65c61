#pragma once
// Standard base64 (RFC 4648, with padding): images travel to the model as data URLs.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

std::string base64_encode(const std::vector<uint8_t>& bytes);
// Throws sg::Error on characters outside the alphabet or a bad length.
std::vector<uint8_t> base64_decode(std::string_view text);

} // namespace sg
