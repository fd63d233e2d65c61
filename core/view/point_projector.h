#pragma once
// Camera::project with the basis and focal length worked out once: project() derives them per call
// (three normalisations and a tangent), which dominated visibility over a 200k-point scene. The same
// arithmetic, so the same results bit for bit (Camera::project is this, constructed per call).
#include "view/camera.h"

namespace sg {

class PointProjector {
  public:
    explicit PointProjector(const Camera& c)
        : eye_(c.eye), forward_(c.forward()), right_(c.right()), up_(c.true_up()), f_(c.focal_px()),
          half_w_(0.5f * float(c.width)), half_h_(0.5f * float(c.height)) {}
    // World -> pixel (x right, y down) plus view depth, as Camera::project.
    [[nodiscard]] glm::vec3 operator()(const glm::vec3& world) const {
        const glm::vec3 d = world - eye_;
        const float z = glm::dot(d, forward_);
        const float x = glm::dot(d, right_);
        const float y = glm::dot(d, up_);
        if (z <= 1e-9f) return {0.0f, 0.0f, z};
        return {half_w_ + f_ * x / z, half_h_ - f_ * y / z, z};
    }

  private:
    glm::vec3 eye_, forward_, right_, up_;
    float f_, half_w_, half_h_;
};

} // namespace sg
