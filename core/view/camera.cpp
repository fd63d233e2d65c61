#include "view/camera.h"
#include "view/point_projector.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace sg {

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection() const {
    return glm::perspective(glm::radians(fov_y_deg), float(width) / float(height), near_plane, far_plane);
}

glm::vec3 Camera::forward() const {
    return glm::normalize(target - eye);
}
glm::vec3 Camera::right() const {
    return glm::normalize(glm::cross(forward(), up));
}
glm::vec3 Camera::true_up() const {
    return glm::cross(right(), forward());
}

float Camera::focal_px() const {
    return 0.5f * float(height) / std::tan(glm::radians(fov_y_deg) * 0.5f);
}

glm::vec3 Camera::project(const glm::vec3& world) const {
    return PointProjector(*this)(world);
}

glm::vec3 Camera::unproject(const glm::vec3& p) const {
    const float f = focal_px();
    const float x = (p.x - 0.5f * float(width)) * p.z / f;
    const float y = (0.5f * float(height) - p.y) * p.z / f;
    return eye + forward() * p.z + right() * x + true_up() * y;
}

glm::mat3 Camera::rotation_cv() const {
    // Rows are the camera axes (x right, y down, z forward) in world coordinates.
    const glm::vec3 r = right(), d = -true_up(), f = forward();
    glm::mat3 R;
    for (int c = 0; c < 3; ++c) {
        R[c][0] = r[c];
        R[c][1] = d[c];
        R[c][2] = f[c];
    }
    return R;
}

glm::vec3 Camera::translation_cv() const {
    return -(rotation_cv() * eye);
}

} // namespace sg
