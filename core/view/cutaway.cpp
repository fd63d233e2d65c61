#include "view/cutaway.h"

namespace sg {

namespace {
struct Cutter {
    const Box& room;
    uint8_t sides;
    float band;
    std::vector<Box> keep; // objects' boxes, a little grown: their own geometry stays

    [[nodiscard]] bool near_side(glm::vec3 p) const {
        const glm::vec3 lo = room.min(), hi = room.max();
        return ((sides & 1) && p.x < lo.x + band) || ((sides & 2) && p.x > hi.x - band) ||
               ((sides & 4) && p.y < lo.y + band) || ((sides & 8) && p.y > hi.y - band);
    }
    [[nodiscard]] bool above_floor(glm::vec3 p) const { return p.z > room.min().z + 0.03f; }
    [[nodiscard]] bool in_object(glm::vec3 p) const {
        for (const Box& b : keep) {
            const glm::vec3 d = glm::abs(p - b.center) - b.size * 0.5f;
            if (d.x <= 0.0f && d.y <= 0.0f && d.z <= 0.0f) return true;
        }
        return false;
    }
    [[nodiscard]] bool cut_point(glm::vec3 p) const {
        return above_floor(p) && near_side(p) && !in_object(p);
    }
    // A face goes when it lies in the band and is not an object's own: a wall is a few large triangles
    // whose centre may well fall inside a bed standing against it, so every corner is tested.
    [[nodiscard]] bool cut_face(glm::vec3 a, glm::vec3 b, glm::vec3 c) const {
        return above_floor((a + b + c) / 3.0f) && near_side(a) && near_side(b) && near_side(c) &&
               !(in_object(a) && in_object(b) && in_object(c));
    }
};
} // namespace

uint8_t sides_facing(const Box& room, glm::vec3 eye) {
    const glm::vec3 lo = room.min(), hi = room.max();
    uint8_t s = 0;
    if (eye.x < lo.x) s |= 1;
    if (eye.x > hi.x) s |= 2;
    if (eye.y < lo.y) s |= 4;
    if (eye.y > hi.y) s |= 8;
    return s;
}

Scene cut_walls(const Scene& scene, const Box& room, uint8_t sides, float band_m) {
    Scene out;
    out.name = scene.name;
    out.source = scene.source;
    out.objects = scene.objects;
    Cutter c{room, sides, band_m, {}};
    for (const Object& o : scene.objects) {
        // Walls and floors that are objects of their own are what is being cut, not what is kept.
        if (o.label == "wall" || o.label == "floor" || o.label == "ceiling") continue;
        Box b = o.box;
        b.size += glm::vec3(0.04f);
        c.keep.push_back(b);
    }
    const PointCloud& pts = scene.points;
    out.points.positions.reserve(pts.size());
    out.points.colors.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        if (c.cut_point(pts.positions[i])) continue;
        out.points.positions.push_back(pts.positions[i]);
        out.points.colors.push_back(pts.colors[i]);
    }
    if (scene.mesh) {
        Mesh m;
        m.positions = scene.mesh->positions;
        m.colors = scene.mesh->colors;
        m.faces.reserve(scene.mesh->faces.size());
        for (const glm::uvec3& f : scene.mesh->faces)
            if (!c.cut_face(m.positions[f.x], m.positions[f.y], m.positions[f.z])) m.faces.push_back(f);
        out.mesh = std::move(m);
    }
    // Objects index the original points; the cut copy is only drawn, never picked through them.
    for (Object& o : out.objects)
        o.point_indices.clear();
    return out;
}

} // namespace sg
