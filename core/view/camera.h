#pragma once
// Pinhole look-at camera: OpenGL conventions (camera looks down -z in its own frame),
// pixel (0,0) at the top-left of the image, depth reported as distance along the view axis in metres.
#include <glm/glm.hpp>

namespace sg {

struct Camera {
    glm::vec3 eye{0.0f, -3.0f, 1.5f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    float fov_y_deg = 90.0f;
    int width = 1000;
    int height = 1000;
    float near_plane = 0.05f;
    float far_plane = 100.0f;

    [[nodiscard]] glm::mat4 view() const;       // world -> camera
    [[nodiscard]] glm::mat4 projection() const; // camera -> clip
    // Camera basis in world coordinates: right, true up, forward (unit vectors).
    [[nodiscard]] glm::vec3 right() const;
    [[nodiscard]] glm::vec3 true_up() const;
    [[nodiscard]] glm::vec3 forward() const;
    // World -> pixel (x right, y down) plus view depth; depth <= 0 means behind the camera.
    [[nodiscard]] glm::vec3 project(const glm::vec3& world) const;
    // Pixel (x, y) and view depth -> world point.
    [[nodiscard]] glm::vec3 unproject(const glm::vec3& pixel_depth) const;
    // Pose as x_cam = R * x_world + T (OpenCV-style camera looking down +z, y down).
    [[nodiscard]] glm::mat3 rotation_cv() const;
    [[nodiscard]] glm::vec3 translation_cv() const;
    [[nodiscard]] float focal_px() const; // vertical focal length in pixels
};

} // namespace sg
