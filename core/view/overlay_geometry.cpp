#include "view/overlay_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sg {

namespace {
float view_depth(const Camera& c, const glm::vec3& p) {
    return glm::dot(p - c.eye, c.forward());
}
} // namespace

std::optional<Segment2> project_segment(const Camera& viewer, const glm::vec3& a, const glm::vec3& b) {
    const float near = viewer.near_plane * 1.01f;
    const float da = view_depth(viewer, a), db = view_depth(viewer, b);
    if (da < near && db < near) return std::nullopt;
    glm::vec3 pa = a, pb = b;
    // Depth is affine along the segment, so the crossing point is a plain interpolation.
    if (da < near) pa = a + (b - a) * ((near - da) / (db - da));
    if (db < near) pb = b + (a - b) * ((near - db) / (da - db));
    const glm::vec3 qa = viewer.project(pa), qb = viewer.project(pb);
    return Segment2{{qa.x, qa.y}, {qb.x, qb.y}};
}

std::vector<Segment2> box_outline(const Camera& viewer, const Box& box) {
    const glm::vec3 lo = box.min(), hi = box.max();
    std::array<glm::vec3, 8> v;
    for (int i = 0; i < 8; ++i)
        v[i] = {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                     {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::vector<Segment2> out;
    for (const auto& e : edges)
        if (auto s = project_segment(viewer, v[e[0]], v[e[1]])) out.push_back(*s);
    return out;
}

std::vector<Segment2> frustum_outline(const Camera& viewer, const Camera& shown, float depth_m) {
    const float h = depth_m * std::tan(glm::radians(shown.fov_y_deg) * 0.5f);
    const float w = h * float(shown.width) / float(std::max(shown.height, 1));
    const glm::vec3 f = shown.forward(), r = shown.right(), u = shown.true_up();
    const glm::vec3 centre = shown.eye + f * depth_m;
    const std::array<glm::vec3, 4> corners = {centre - r * w + u * h, centre + r * w + u * h,
                                              centre + r * w - u * h, centre - r * w - u * h};
    std::vector<Segment2> out;
    for (int i = 0; i < 4; ++i) {
        if (auto s = project_segment(viewer, shown.eye, corners[i])) out.push_back(*s);
        if (auto s = project_segment(viewer, corners[i], corners[(i + 1) % 4])) out.push_back(*s);
    }
    // A tick on the top edge tells up from down, as in most viewers' camera glyphs.
    if (auto s = project_segment(viewer, centre + u * h, centre + u * (h * 1.35f))) out.push_back(*s);
    return out;
}

bool clip_to_rect(Segment2& s, glm::vec2 lo, glm::vec2 hi) {
    const glm::vec2 d = s.b - s.a;
    float t0 = 0.0f, t1 = 1.0f;
    const float p[4] = {-d.x, d.x, -d.y, d.y};
    const float q[4] = {s.a.x - lo.x, hi.x - s.a.x, s.a.y - lo.y, hi.y - s.a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0f) {
            if (q[i] < 0.0f) return false;
            continue;
        }
        const float t = q[i] / p[i];
        if (p[i] < 0.0f)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const glm::vec2 a = s.a;
    s.a = a + d * t0;
    s.b = a + d * t1;
    return true;
}

std::optional<glm::vec2> label_anchor(const Camera& viewer, const Box& box) {
    const glm::vec3 top{box.center.x, box.center.y, box.max().z};
    if (view_depth(viewer, top) < viewer.near_plane) return std::nullopt;
    const glm::vec3 p = viewer.project(top);
    return glm::vec2(p.x, p.y);
}

} // namespace sg
