// The one JSON entry point (util/json_file), which --extra-body, the OLT, query and results readers and
// the server's replies all go through: a value no deeper than kMaxJsonDepth that copies, compares and
// dumps without recursing off the stack, or sg::Error; its bounded excerpt stays bounded.
#include "util/error.h"
#include "util/json_file.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {
size_t depth_of(const nlohmann::json& j) {
    size_t d = 0;
    if (j.is_structured())
        for (const auto& v : j)
            d = std::max(d, depth_of(v));
    return d + (j.is_structured() ? 1 : 0);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const nlohmann::json soft = sg::try_parse_json(text);
    try {
        const nlohmann::json j = sg::parse_json_text(text, "--extra-body");
        if (soft.is_discarded() || depth_of(j) > sg::kMaxJsonDepth) __builtin_trap();
        const nlohmann::json copy = j;
        if (!(copy == j)) __builtin_trap();
        (void)j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        if (sg::json_excerpt(j).size() > 200) __builtin_trap();
        if (j.is_object())
            for (const auto& [k, v] : j.items())
                if (sg::json_excerpt(v).size() > 200) __builtin_trap();
    } catch (const sg::Error& e) {
        if (!soft.is_discarded()) __builtin_trap(); // the two entries must agree
        if (std::string_view(e.what()).size() > 600) __builtin_trap();
    }
    return 0;
}
