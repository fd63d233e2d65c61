#include "prompt/box_top_markers.h"

#include "image/font.h"
#include "view/point_projector.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace sg {

std::vector<Marker> box_top_markers(const Scene& scene, const Camera& camera, const std::vector<int>& ids,
                                    const MarkerStyle& style) {
    const PointProjector project(camera);
    const float w = float(camera.width), h = float(camera.height);
    auto inside = [&](const glm::vec3& q) {
        return q.z > camera.near_plane && q.x >= 0.0f && q.y >= 0.0f && q.x < w && q.y < h;
    };
    const Font& font = Font::default_font();
    const float px = style.font_px > 0.0f ? style.font_px : std::max(11.0f, 26.0f * h / 1000.0f);
    std::unordered_map<int, const Object*> by_id; // find() per id is quadratic over a scan's objects
    by_id.reserve(scene.objects.size());
    for (const auto& o : scene.objects)
        by_id.emplace(o.id, &o); // the first of a repeated id, as find() gives
    std::vector<Marker> out;
    for (int id : ids) {
        const auto it = by_id.find(id);
        if (it == by_id.end()) continue;
        const Object* o = it->second;
        const glm::vec3 lo = o->box.min(), hi = o->box.max();
        bool any_inside = false, top_in_front = true;
        glm::vec2 top(0.0f);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
            const glm::vec3 q = project(corner);
            any_inside = any_inside || inside(q);
            if (c & 4) {
                top_in_front = top_in_front && q.z > camera.near_plane;
                top += glm::vec2(q.x, q.y) * 0.25f;
            }
        }
        if (!any_inside || !top_in_front || !inside({top.x, top.y, camera.near_plane + 1.0f})) continue;
        Marker m;
        m.id = id;
        m.anchor_x = m.x = top.x;
        m.anchor_y = m.y = top.y;
        const auto [tw, th] = font.measure(std::to_string(id), px);
        m.width = tw + int(px * 0.5f);
        m.height = th + int(px * 0.15f);
        out.push_back(m);
    }
    return out;
}

} // namespace sg
