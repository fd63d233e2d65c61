#pragma once
// Triangles for the CPU backend (meshes and the solid faces of layout boxes), with the shading of
// shaders/mesh.frag.glsl: vertex colours interpolated perspective-correctly, times a light factor from
// the face normal. Coverage follows GL's rules: pixel centres, 1/256-pixel vertex snapping, a strict
// fill rule on shared edges; triangles crossing the near plane are clipped.
#include "render/cpu_target.h"
#include "util/thread_pool.h"

#include <glm/glm.hpp>

#include <vector>

namespace sg::cpu {

struct TriangleParams {
    glm::mat4 view{1.0f};
    float p00 = 1.0f, p11 = 1.0f; // projection scales of glm::perspective
    float near_plane = 0.05f, far_plane = 100.0f;
    float clip_z = 1e30f;        // fragments above this world height are discarded (ceiling cut)
    bool texture = true;         // false: flat grey, still shaded
    bool polygon_offset = false; // glPolygonOffset(1, 1): only the tested depth moves back
    bool wide_vectors = true;    // see RasterState::wide
};

// A triangle list: indexed by `faces`, or consecutive vertex triples when faces is null.
struct TriangleInput {
    const glm::vec3* positions = nullptr;
    const Rgb8* colors = nullptr;
    size_t n_vertices = 0;
    const glm::uvec3* faces = nullptr;
    size_t n_triangles = 0;
};

class TriangleRaster {
  public:
    // Projects the vertices and sorts the triangles into bands, on all threads. `input` must stay alive
    // until the bands are drawn.
    void prepare(const TriangleInput& input, const TriangleParams& params, const Frame& frame,
                 ThreadPool& pool);
    // Draws band `b` of the frame given to prepare().
    void draw_band(int b, const Band& band) const;
    // Whether no triangle touches band `b`, so drawing it would change nothing.
    [[nodiscard]] bool band_empty(int b) const;

    struct ScreenVertex {
        float x, y;  // pixels, x right, y down; valid when w >= near
        float inv_w; // 1 / view depth
        float w;     // view depth
    };

  private:
    TriangleInput in_;
    TriangleParams params_;
    Frame frame_;
    size_t chunks_ = 0, bands_ = 0;
    std::vector<ScreenVertex> screen_;
    std::vector<std::vector<uint32_t>> bins_; // [chunk * bands + band]: triangle index, top bit = clip
};

} // namespace sg::cpu
