// The options table (pipeline/grounding_settings), which the command line, config.json, the inspector and
// Python keywords all go through: each value is set or refused with sg::Error, and whatever it sets
// stays inside the declared limits and reads back as it was set.
// Input: pairs of lines, a setting's key or option name and its command-line text ("fov", "1e3").
#include "pipeline/grounding_settings.h"
#include "pipeline/option_limits.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {
const sg::Setting* named(std::string_view name) {
    if (name.substr(0, 2) == "--") name.remove_prefix(2);
    if (const auto* s = sg::find_setting_by_key(name)) return s;
    for (const auto& s : sg::grounding_settings())
        if (s.option == name) return &s;
    return nullptr;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    sg::GroundingOptions options;
    for (size_t pos = 0; pos < in.size();) {
        const size_t a = std::min(in.find('\n', pos), in.size());
        const size_t b = a < in.size() ? std::min(in.find('\n', a + 1), in.size()) : a;
        const std::string_view name = in.substr(pos, a - pos);
        const std::string text(a < in.size() ? in.substr(a + 1, b - a - 1) : std::string_view());
        pos = b + 1;
        const sg::Setting* s = named(name);
        if (!s) continue;
        try {
            const nlohmann::json value =
                s->is_switch() ? nlohmann::json(s->switch_value) : s->parse(text, "--x");
            s->set(options, value, "--x");
        } catch (const sg::Error&) {
        }
    }
    try {
        sg::limits::check_grounding_options(options, "--");
    } catch (const sg::Error&) {
        __builtin_trap(); // a value the table accepted is outside the limits it declares
    }
    // Every value reads back in the form the table sets it from (config.json and --resume rely on it).
    sg::GroundingOptions copy;
    for (const auto& s : sg::grounding_settings()) {
        try {
            s.set(copy, s.get(options), s.key);
        } catch (const sg::Error&) {
            __builtin_trap();
        }
    }
    if (sg::grounding_options_json(copy) != sg::grounding_options_json(options)) __builtin_trap();
    return 0;
}
