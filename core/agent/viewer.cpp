#include "agent/viewer.h"

#include <cmath>

namespace sg {

namespace {
glm::vec3 flat_unit(glm::vec3 v, const glm::vec3& fallback) {
    v.z = 0.0f;
    const float len = glm::length(v);
    return len > 1e-5f ? v / len : fallback;
}
} // namespace

ViewerFrame ViewerFrame::from_camera(const Camera& camera, std::string source) {
    ViewerFrame f;
    f.eye = camera.eye;
    f.forward = flat_unit(camera.target - camera.eye, {0.0f, 1.0f, 0.0f});
    f.right = glm::vec3(f.forward.y, -f.forward.x, 0.0f); // forward x up(+z)
    f.source = std::move(source);
    return f;
}

ViewerFrame ViewerFrame::standing_at(const glm::vec3& position, const glm::vec3& look_at,
                                     std::string source) {
    Camera c;
    c.eye = position;
    c.target = look_at;
    return from_camera(c, std::move(source));
}

float ViewerFrame::bearing(const glm::vec3& p) const {
    const float z = depth(p);
    const float x = lateral(p);
    return std::atan2(x, std::max(z, 0.05f));
}

} // namespace sg
