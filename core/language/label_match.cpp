#include "language/label_match.h"

#include <algorithm>
#include <cctype>

namespace sg {

namespace {
std::string normalise(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    while (!s.empty() && s.back() == 's')
        s.pop_back();
    return s;
}
} // namespace

// Placeholder: exact match after lower-casing and plural stripping (replaced by the language module).
std::vector<std::string> match_labels(const std::string& phrase,
                                      const std::vector<std::string>& scene_labels) {
    std::vector<std::string> out;
    const std::string p = normalise(phrase);
    for (const auto& l : scene_labels)
        if (normalise(l) == p && std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
    return out;
}

} // namespace sg
