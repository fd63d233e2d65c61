#include "render/renderer.h"

#include "util/error.h"

#include <cmath>
#include <cstdint>

namespace sg {

RenderMode parse_render_mode(const std::string& name) {
    if (name == "auto") return RenderMode::Auto;
    if (name == "points") return RenderMode::Points;
    if (name == "mesh") return RenderMode::Mesh;
    if (name == "boxes" || name == "layout") return RenderMode::Boxes;
    throw Error("--mode", "unknown render mode '" + name + "' (expected auto, points, mesh, boxes)");
}

std::string to_string(RenderMode mode) {
    switch (mode) {
    case RenderMode::Auto:
        return "auto";
    case RenderMode::Points:
        return "points";
    case RenderMode::Mesh:
        return "mesh";
    case RenderMode::Boxes:
        return "boxes";
    }
    return "auto";
}

RenderMode resolve_render_mode(const Scene& s, RenderMode m) {
    const bool has_mesh = s.mesh && !s.mesh->empty();
    if (m == RenderMode::Auto)
        return has_mesh ? RenderMode::Mesh : !s.points.empty() ? RenderMode::Points : RenderMode::Boxes;
    if (m == RenderMode::Mesh && !has_mesh)
        throw Error(s.source.empty() ? s.name : s.source, "has no mesh to render (try --mode points)");
    if (m == RenderMode::Points && s.points.empty())
        throw Error(s.source.empty() ? s.name : s.source, "has no points to render (try --mode boxes)");
    return m;
}

Rgb8 label_color(const std::string& label) {
    // FNV-1a of the label picks a hue; saturation and value stay in a pleasant, readable band.
    uint32_t h = 2166136261u;
    for (unsigned char c : label)
        h = (h ^ c) * 16777619u;
    const float hue = float(h % 360u) / 60.0f, s = 0.45f, v = 0.85f;
    const float c = v * s, x = c * (1.0f - std::fabs(std::fmod(hue, 2.0f) - 1.0f)), m = v - c;
    glm::vec3 rgb;
    switch (int(hue)) {
    case 0:
        rgb = {c, x, 0};
        break;
    case 1:
        rgb = {x, c, 0};
        break;
    case 2:
        rgb = {0, c, x};
        break;
    case 3:
        rgb = {0, x, c};
        break;
    case 4:
        rgb = {x, 0, c};
        break;
    default:
        rgb = {c, 0, x};
        break;
    }
    return Rgb8((rgb + m) * 255.0f);
}

} // namespace sg
