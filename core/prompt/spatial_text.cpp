#include "prompt/spatial_text.h"

#include "prompt/utterance_text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace sg {

namespace {
bool plain_label_char(unsigned char c) {
    return std::isalnum(c) || c >= 0x80 || (c != 0 && std::strchr(" _-/'.&()+#", c));
}
} // namespace

std::string prompt_label(const std::string& label) {
    if (!label.empty() && std::all_of(label.begin(), label.end(), [](char c) { return plain_label_char(c); }))
        return prompt_utterance(
            label); // escaped anyway: a valid-looking byte >= 0x80 may still be a C1 control
    std::string escaped;
    for (const char c : label) {
        if (c == '"' || c == '\\') escaped += '\\';
        escaped += c;
    }
    std::string quoted = "\""; // appended piecewise: GCC 12's -Wrestrict misfires on "x" + s + "x"
    quoted += prompt_utterance(escaped);
    quoted += '"';
    return quoted;
}

std::string spatial_text(const Scene& scene, const SpatialTextOptions& options) {
    std::string out;
    char numbers[160];
    for (const auto& o : scene.objects) {
        if (!options.only_ids.empty() &&
            std::find(options.only_ids.begin(), options.only_ids.end(), o.id) == options.only_ids.end())
            continue;
        out += "id ";
        out += std::to_string(o.id);
        out += ": ";
        out += prompt_label(o.label);
        if (options.positions) {
            std::snprintf(numbers, sizeof numbers,
                          ", size (w %.2f, l %.2f, h %.2f), centre (%.2f, %.2f, %.2f)", o.box.size.x,
                          o.box.size.y, o.box.size.z, o.box.center.x, o.box.center.y, o.box.center.z);
            out += numbers;
        }
        out += '\n';
    }
    return out;
}

} // namespace sg
