#pragma once
// What a layout render (RenderMode::Boxes, an OLT without geometry) draws, so that a model can read it:
//   - a light floor under the layout, drawn first and kept out of the depth image (it lies below every
//     box, so painting it first is right for any eye above it, and it hides nothing);
//   - solid boxes, faces lit as meshes are, edges on top;
//   - see-through boxes: those that hold a smaller object (a bookshelf and its books, a table and the
//     chairs under it), are room-scale (a side of 2.5 m) or large (a footprint of 2 m^2: a bed). Their
//     camera-facing faces tint, like glass, whatever is inside or behind them, and enter the depth image only
//     where nothing solid was drawn, so the markers of the objects they hold pass the depth test while their
//     own exposed faces still carry theirs.
// Every face is culled by its plane against the eye, so a box around the eye draws no face at all.
// Both backends draw these same primitives and share composite_glass(), so they agree as for any render.
#include "render/box_geometry.h"
#include "image/image.h"

#include <cstdint>
#include <vector>

namespace sg {

// Per object: whether it is drawn see-through.
std::vector<bool> see_through_boxes(const std::vector<Object>& objects);

struct BoxLayout {
    ColoredVertices floor; // two triangles, or none when the eye is not above the floor
    ColoredVertices solid; // faces toward the eye of the solid boxes
    ColoredVertices glass; // faces toward the eye of the see-through boxes
    ColoredVertices edges; // every box, when the wireframe is on
};

BoxLayout box_layout(const std::vector<Object>& objects, const glm::vec3& eye, bool wireframe);

// The composite, one pixel: the frame was drawn as floor, then solid faces and edges (colour, view
// depth `solid`, 0 where nothing), and the glass alone (its colour, view depth `glass`). Glass tints a
// pixel where it lies in front of what was drawn (by a margin, so a box's own front edges, which lie on
// its faces, stay untinted in both backends), and gives its depth where nothing solid was drawn.
inline bool glass_tints(float glass, float solid) {
    constexpr float kInFront_m = 0.02f;
    return glass > 0.0f && (solid == 0.0f || glass < solid - kInFront_m);
}
inline uint8_t glass_tint(uint8_t solid, uint8_t glass) {
    constexpr int kAlpha = 77; // of 256
    return uint8_t((int(solid) * (256 - kAlpha) + int(glass) * kAlpha + 128) >> 8);
}
// The same over whole frames (the GL backend; the CPU backend applies it band by band).
void composite_glass(ImageRgb& color, DepthImage& depth, const ImageRgb& glass_color,
                     const DepthImage& glass_depth);

} // namespace sg
