#include "agent/attributes.h"

#include <algorithm>
#include <cmath>

namespace sg {

namespace {
constexpr float kColorWeight = 0.8f;
constexpr float kShapeWeight = 0.4f;

// Hue in degrees, saturation and value in [0, 1].
void to_hsv(const glm::vec3& rgb, float& h, float& s, float& v) {
    const float mx = std::max({rgb.x, rgb.y, rgb.z}), mn = std::min({rgb.x, rgb.y, rgb.z});
    v = mx;
    s = mx > 1e-6f ? (mx - mn) / mx : 0.0f;
    const float d = mx - mn;
    if (d < 1e-6f)
        h = 0.0f;
    else if (mx == rgb.x)
        h = 60.0f * std::fmod((rgb.y - rgb.z) / d + 6.0f, 6.0f);
    else if (mx == rgb.y)
        h = 60.0f * ((rgb.z - rgb.x) / d + 2.0f);
    else
        h = 60.0f * ((rgb.x - rgb.y) / d + 4.0f);
}

std::string name_of(const glm::vec3& rgb) {
    float h, s, v;
    to_hsv(rgb, h, s, v);
    if (v < 0.22f) return "black";
    if (s < 0.18f) return v > 0.7f ? "white" : "gray";
    if ((h < 45.0f || h >= 340.0f) && v < 0.65f) return "brown";
    if (h < 15.0f || h >= 340.0f) return "red";
    if (h < 45.0f) return s < 0.5f ? "beige" : "orange";
    if (h < 70.0f) return s < 0.4f ? "beige" : "yellow";
    if (h < 170.0f) return "green";
    if (h < 260.0f) return "blue";
    if (h < 300.0f) return "purple";
    return "pink";
}

std::string family(const std::string& c) {
    if (c == "grey" || c == "silver") return "gray";
    if (c == "tan" || c == "cream" || c == "gold" || c == "golden") return "beige";
    if (c == "maroon") return "red";
    if (c == "navy" || c == "teal" || c == "turquoise") return "blue";
    if (c == "violet") return "purple";
    return c;
}

float aspect(const Box& b) {
    const float lo = std::max(std::min(b.size.x, b.size.y), 1e-3f);
    return std::max(b.size.x, b.size.y) / lo;
}
} // namespace

bool colors_agree(const std::string& said, const std::string& seen) {
    const std::string a = family(said), b = family(seen);
    return a == b || (a == "brown" && b == "beige") || (a == "beige" && b == "brown");
}

std::string object_color_name(const Scene& scene, const Object& o) {
    const auto& pts = scene.points;
    if (o.point_indices.empty() || pts.colors.size() != pts.positions.size()) return {};
    glm::vec3 sum(0.0f);
    size_t n = 0;
    for (uint32_t i : o.point_indices)
        if (i < pts.colors.size()) {
            sum += glm::vec3(pts.colors[i]) / 255.0f;
            ++n;
        }
    return n == 0 ? std::string() : name_of(sum / float(n));
}

AttributeEvidence score_attributes(const Scene& scene, const std::vector<const Object*>& candidates,
                                   const TargetPhrase& target) {
    AttributeEvidence ev;
    ev.scores.assign(candidates.size(), 0.0f);
    for (size_t i = 0; i < candidates.size(); ++i) {
        const Object& o = *candidates[i];
        const std::string seen = object_color_name(scene, o);
        ev.seen_colors.push_back(seen);
        if (!seen.empty()) {
            ev.colors_known = true;
            for (const auto& c : target.colors)
                if (colors_agree(c, seen)) ev.scores[i] += kColorWeight;
            for (const auto& c : target.negated_colors)
                if (colors_agree(c, seen)) ev.scores[i] -= kColorWeight;
        }
        for (const auto& s : target.shapes) {
            const float squareness = std::exp(-(aspect(o.box) - 1.0f) / 0.3f);
            if (s == "round" || s == "circular" || s == "square" || s == "oval")
                ev.scores[i] += kShapeWeight * squareness;
            if (s == "rectangular" || s == "rectangle") ev.scores[i] += kShapeWeight * (1.0f - squareness);
        }
    }
    return ev;
}

} // namespace sg
