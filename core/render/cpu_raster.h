#pragma once
// The per-triangle rasteriser of the CPU backend: exact integer coverage (1/256-pixel snapping,
// pixel centres, a strict fill rule), then the fragment stage of shaders/mesh.frag.glsl four pixels
// at a time: perspective-correct colour and view depth, ceiling-cut discard, depth test, writes.
#include "render/cpu_target.h"

#include <glm/glm.hpp>

namespace sg::cpu {

// A vertex ready to rasterise: pixel position, 1 / view depth and the attributes GL interpolates.
struct RasterVertex {
    float x, y, inv_w;
    glm::vec3 color; // 0..255
    float world_z;
};

// What is the same for every triangle of a frame.
struct RasterState {
    float far_plane = 100.0f;
    float clip_z = 1e30f;      // fragments above this world height are discarded
    float offset_units = 0.0f; // polygon offset: one depth-buffer step in 1/w, or 0 for none
    bool texture = true;       // false: flat grey
    bool wide = true;          // eight lanes where the CPU has AVX2 (else four)
};

// The light factor of shaders/mesh.frag.glsl for the face through three world points.
float face_light(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// Draws the part of one triangle inside the band's rows. `face` holds the world corners of the face it
// was cut from: they give the light and whether the ceiling cut can reach it (computed only once the
// triangle is known to cover a pixel centre: most mesh triangles of a band cover none).
void raster_triangle(const RasterVertex (&v)[3], const glm::vec3* const (&face)[3], const RasterState& state,
                     const Band& band);

} // namespace sg::cpu
