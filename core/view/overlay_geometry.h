#pragma once
// Lines drawn over a rendered image (the inspector's views, figures): object boxes and the grounding camera's
// frustum, clipped at the near plane so geometry behind the viewer never turns into lines across the screen.
#include "scene/box.h"
#include "view/camera.h"

#include <optional>
#include <vector>

namespace sg {

struct Segment2 {
    glm::vec2 a, b; // pixels of the viewing camera's image, y down
};

// A world segment as seen by `viewer`; nullopt when it lies wholly behind the near plane.
std::optional<Segment2> project_segment(const Camera& viewer, const glm::vec3& a, const glm::vec3& b);
std::vector<Segment2> box_outline(const Camera& viewer, const Box& box);
// The pyramid of `shown` (eye to the corners of its image plane at `depth_m`) plus the far rectangle.
std::vector<Segment2> frustum_outline(const Camera& viewer, const Camera& shown, float depth_m);
// Cuts a segment to a rectangle (Liang-Barsky); false when nothing of it is inside. Points just past
// the near plane project very far away, so lines are cut before anything walks along them.
bool clip_to_rect(Segment2& segment, glm::vec2 lo, glm::vec2 hi);
// Centre of the box's top face, where a label goes; nullopt when behind the viewer.
std::optional<glm::vec2> label_anchor(const Camera& viewer, const Box& box);

} // namespace sg
