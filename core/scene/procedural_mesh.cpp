#include "scene/procedural_mesh.h"

#include "scene/procedural.h"

#include <algorithm>
#include <cmath>

namespace sg {

namespace {
// Deterministic per-vertex noise in [0, 1) (a hash, so the mesh is the same on every platform).
float noise(uint32_t i) {
    i = (i ^ 61u) ^ (i >> 16);
    i *= 9u;
    i ^= i >> 4;
    i *= 0x27d4eb2du;
    i ^= i >> 15;
    return float(i >> 8) / float(1u << 24);
}

// One face of a box as origin + two edge vectors.
struct Quad {
    glm::vec3 o, u, v;
};

void quads_of(const glm::vec3& lo, const glm::vec3& hi, Quad out[6]) {
    const glm::vec3 s = hi - lo;
    const glm::vec3 ex{s.x, 0, 0}, ey{0, s.y, 0}, ez{0, 0, s.z};
    out[0] = {lo, ey, ex};      // bottom
    out[1] = {lo + ez, ex, ey}; // top
    out[2] = {lo, ex, ez};      // front
    out[3] = {lo + ey, ez, ex}; // back
    out[4] = {lo, ez, ey};      // left
    out[5] = {lo + ex, ey, ez}; // right
}
} // namespace

Scene make_tessellated_room(size_t target_faces) {
    Scene scene = make_procedural_room();
    const Mesh boxes = *scene.mesh; // 8 corners per box part, in order
    const size_t parts = boxes.positions.size() / 8;
    double area = 0.0;
    for (size_t p = 0; p < parts; ++p) {
        const glm::vec3 s = boxes.positions[8 * p + 7] - boxes.positions[8 * p];
        area += 2.0 * (double(s.x) * s.y + double(s.y) * s.z + double(s.x) * s.z);
    }
    // Square cells of one size everywhere: two triangles per cell.
    const float cell = float(std::sqrt(area / (double(target_faces) / 2.0)));

    Mesh m;
    for (size_t p = 0; p < parts; ++p) {
        Quad quads[6];
        quads_of(boxes.positions[8 * p], boxes.positions[8 * p + 7], quads);
        const glm::vec3 base(boxes.colors[8 * p]);
        for (const Quad& q : quads) {
            const int nu = std::max(1, int(std::lround(glm::length(q.u) / cell)));
            const int nv = std::max(1, int(std::lround(glm::length(q.v) / cell)));
            const auto first = uint32_t(m.positions.size());
            for (int j = 0; j <= nv; ++j)
                for (int i = 0; i <= nu; ++i) {
                    const auto id = uint32_t(m.positions.size());
                    m.positions.push_back(q.o + q.u * (float(i) / float(nu)) + q.v * (float(j) / float(nv)));
                    const float shade = 0.85f + 0.15f * noise(id);
                    m.colors.push_back(Rgb8(glm::min(base * shade, glm::vec3(255.0f))));
                }
            for (int j = 0; j < nv; ++j)
                for (int i = 0; i < nu; ++i) {
                    const uint32_t a = first + uint32_t(j * (nu + 1) + i), b = a + 1,
                                   c = a + uint32_t(nu + 1), d = c + 1;
                    m.faces.push_back({a, b, d});
                    m.faces.push_back({a, d, c});
                }
        }
    }
    scene.mesh = std::move(m);
    scene.name = "tessellated_room";
    scene.source = "procedural:tessellated_room";
    return scene;
}

} // namespace sg
