#pragma once
// Axis-aligned box in the OLT convention: centre + full size, metres, +z up.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace sg {

struct Box {
    glm::vec3 center{0.0f};
    glm::vec3 size{0.0f};

    static Box from_min_max(const glm::vec3& lo, const glm::vec3& hi) { return {(lo + hi) * 0.5f, hi - lo}; }
    [[nodiscard]] glm::vec3 min() const { return center - size * 0.5f; }
    [[nodiscard]] glm::vec3 max() const { return center + size * 0.5f; }
    [[nodiscard]] float volume() const { return size.x * size.y * size.z; }
    [[nodiscard]] bool contains(const glm::vec3& p) const {
        const glm::vec3 lo = min(), hi = max();
        return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
    }
    [[nodiscard]] Box united(const Box& other) const {
        return from_min_max(glm::min(min(), other.min()), glm::max(max(), other.max()));
    }
};

// Axis-aligned 3D intersection over union; 0 for degenerate boxes and for a box holding a NaN or an
// infinity (glm::max passes NaN through one way only, and a NaN box scored 1.0 against its neighbour).
inline float iou(const Box& a, const Box& b) {
    const glm::vec3 s = a.center + a.size + b.center + b.size;
    if (!(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z))) return 0.0f;
    const glm::vec3 lo = glm::max(a.min(), b.min());
    const glm::vec3 hi = glm::min(a.max(), b.max());
    const glm::vec3 d = glm::max(hi - lo, glm::vec3(0.0f));
    const float inter = d.x * d.y * d.z;
    const float uni = a.volume() + b.volume() - inter;
    return uni > 0.0f ? inter / uni : 0.0f;
}

// Gap between two boxes (0 when they touch or overlap): the "next to" distance.
inline float gap(const Box& a, const Box& b) {
    const glm::vec3 d = glm::max(glm::max(a.min() - b.max(), b.min() - a.max()), glm::vec3(0.0f));
    return glm::length(d);
}

} // namespace sg
