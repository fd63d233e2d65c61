#pragma once
// Boxes as geometry: solid faces and edges for layout renders, surface samples for visibility tests.
#include "scene/scene.h"

#include <vector>

namespace sg {

struct ColoredVertices {
    std::vector<glm::vec3> positions;
    std::vector<Rgb8> colors;
};

// 12 triangles per object box, coloured by label (non-indexed triangle list).
ColoredVertices box_faces(const std::vector<Object>& objects);
// 12 edges per object box as a line list, a darker shade of the face colour.
ColoredVertices box_edges(const std::vector<Object>& objects);
// Points on the six faces of a box, about `per_face` x `per_face` each (visibility of boxes-only scenes).
std::vector<glm::vec3> box_surface_samples(const Box& box, int per_face = 12);

} // namespace sg
