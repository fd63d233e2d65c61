#pragma once
// Boxes as geometry: solid faces and edges for layout renders, surface samples for visibility tests.
#include "scene/scene.h"

#include <vector>

namespace sg {

struct ColoredVertices {
    std::vector<glm::vec3> positions;
    std::vector<Rgb8> colors;
    [[nodiscard]] bool empty() const { return positions.empty(); }
};

// The faces of the picked boxes (one flag per object) whose outer side faces `eye`, two triangles each,
// coloured by label (non-indexed triangle list). A back-face cull decided by the face planes, so every
// backend draws the same triangles; a box around the eye draws none.
ColoredVertices box_faces_toward(const std::vector<Object>& objects, const std::vector<bool>& include,
                                 const glm::vec3& eye);
// 12 edges per object box as a line list, a darker shade of the face colour.
ColoredVertices box_edges(const std::vector<Object>& objects);
// Points on the six faces of a box, about `per_face` x `per_face` each (visibility of boxes-only scenes).
std::vector<glm::vec3> box_surface_samples(const Box& box, int per_face = 12);

} // namespace sg
