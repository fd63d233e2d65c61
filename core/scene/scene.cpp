#include "scene/scene.h"

#include <limits>

namespace sg {

Box Scene::bounds() const {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    bool any = false;
    auto add = [&](const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        any = true;
    };
    for (const auto& p : points.positions)
        add(p);
    if (mesh)
        for (const auto& p : mesh->positions)
            add(p);
    if (!any)
        for (const auto& o : objects) {
            add(o.box.min());
            add(o.box.max());
        }
    return any ? Box::from_min_max(lo, hi) : Box{};
}

size_t Scene::memory_bytes() const {
    size_t bytes = points.positions.size() * sizeof(glm::vec3) + points.colors.size() * sizeof(Rgb8);
    if (mesh)
        bytes += mesh->positions.size() * sizeof(glm::vec3) + mesh->colors.size() * sizeof(Rgb8) +
                 mesh->faces.size() * sizeof(glm::uvec3);
    for (const auto& o : objects)
        bytes += sizeof(Object) + o.label.size() + o.point_indices.size() * 4;
    return bytes;
}

} // namespace sg
