#include "synth/color_name.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sg::synth {

std::string color_name(const glm::vec3& rgb) {
    const float r = rgb.x, g = rgb.y, b = rgb.z;
    const float mx = std::max({r, g, b}), mn = std::min({r, g, b});
    const float v = mx, s = mx > 0 ? (mx - mn) / mx : 0.0f;
    float h = 0.0f; // degrees
    if (mx > mn) {
        if (mx == r)
            h = 60.0f * std::fmod((g - b) / (mx - mn), 6.0f);
        else if (mx == g)
            h = 60.0f * ((b - r) / (mx - mn) + 2.0f);
        else
            h = 60.0f * ((r - g) / (mx - mn) + 4.0f);
        if (h < 0) h += 360.0f;
    }
    if (v < 0.18f) return "black";
    if (s < 0.15f || (s < 0.25f && v < 0.35f)) return v > 0.78f ? "white" : (v < 0.3f ? "black" : "gray");
    if (h < 15.0f || h >= 340.0f) {
        if (v < 0.5f) return "brown";
        return s < 0.45f ? "pink" : "red";
    }
    if (h < 45.0f) {
        if (v < 0.62f) return "brown";
        if (s < 0.45f) return "beige";
        return "orange";
    }
    if (h < 70.0f) {
        if (v < 0.5f) return "brown";
        return s < 0.4f ? "beige" : "yellow";
    }
    if (h < 165.0f) return "green";
    if (h < 255.0f) return "blue";
    if (h < 290.0f) return "purple";
    return v > 0.5f && s < 0.6f ? "pink" : "purple";
}

DominantColor dominant_color(const Instance& inst, uint64_t seed) {
    PointCloud pts;
    Rng rng(seed);
    const double area = surface_area(inst);
    if (area <= 0.0) return {"gray", 0.0f};
    sample_surface(inst, 3000.0 / area, rng, pts);
    static const std::array<const char*, 12> names = {"black",  "gray",   "white", "brown", "beige",  "red",
                                                      "orange", "yellow", "green", "blue",  "purple", "pink"};
    std::array<int, names.size()> votes{};
    for (const auto& c : pts.colors) {
        const std::string n = color_name(glm::vec3(c) / 255.0f);
        for (size_t i = 0; i < names.size(); ++i)
            if (n == names[i]) ++votes[i];
    }
    const size_t best = size_t(std::max_element(votes.begin(), votes.end()) - votes.begin());
    return {names[best], pts.size() ? float(votes[best]) / float(pts.size()) : 0.0f};
}

} // namespace sg::synth
