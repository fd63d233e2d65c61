#include "render/box_geometry.h"

#include "render/renderer.h"

namespace sg {

namespace {
glm::vec3 corner(const Box& b, int i) {
    const glm::vec3 lo = b.min(), hi = b.max();
    return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
}
// Faces as corner quads (indices into corner()).
constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                              {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// Outward normals of kQuads, in order.
constexpr glm::vec3 kNormals[6] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};

} // namespace

ColoredVertices box_faces_toward(const std::vector<Object>& objects, const std::vector<bool>& include,
                                 const glm::vec3& eye) {
    ColoredVertices out;
    for (size_t i = 0; i < objects.size(); ++i) {
        if (!include[i]) continue;
        const Object& o = objects[i];
        const Rgb8 c = label_color(o.label);
        for (int f = 0; f < 6; ++f) {
            const auto& q = kQuads[f];
            // Strictly in front of the face plane; a face seen edge-on covers no pixel anyway.
            if (!(glm::dot(kNormals[f], eye - corner(o.box, q[0])) > 0.0f)) continue;
            for (int k : {0, 1, 2, 0, 2, 3}) {
                out.positions.push_back(corner(o.box, q[k]));
                out.colors.push_back(c);
            }
        }
    }
    return out;
}

ColoredVertices box_edges(const std::vector<Object>& objects) {
    ColoredVertices out;
    for (const auto& o : objects) {
        const Rgb8 c = Rgb8(glm::vec3(label_color(o.label)) * 0.45f);
        for (const auto& e : kEdges)
            for (int k : e) {
                out.positions.push_back(corner(o.box, k));
                out.colors.push_back(c);
            }
    }
    return out;
}

std::vector<glm::vec3> box_surface_samples(const Box& box, int n) {
    std::vector<glm::vec3> out;
    out.reserve(size_t(6 * n * n));
    for (const auto& q : kQuads) {
        const glm::vec3 a = corner(box, q[0]), b = corner(box, q[1]), d = corner(box, q[3]);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const float u = (float(i) + 0.5f) / float(n), v = (float(j) + 0.5f) / float(n);
                out.push_back(a + (b - a) * u + (d - a) * v);
            }
    }
    return out;
}

} // namespace sg
