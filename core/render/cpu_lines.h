#pragma once
// One-pixel lines for the CPU backend (the edges of layout boxes): a pixel per column of an x-major line
// (per row of a y-major one) where the line crosses the pixel-centre line, like GL's diamond-exit rule
// away from the end points. Flat colour, depth interpolated perspective-correctly.
#include "render/cpu_target.h"
#include "util/thread_pool.h"

#include <glm/glm.hpp>

#include <vector>

namespace sg::cpu {

struct LineParams {
    glm::mat4 view{1.0f};
    float p00 = 1.0f, p11 = 1.0f;
    float near_plane = 0.05f, far_plane = 100.0f;
    bool texture = true;
};

class LineRaster {
  public:
    // Segments are consecutive vertex pairs. Box edges are a few hundred segments, so their fragments
    // are made here on one thread (microseconds); only the depth-tested writes run per band.
    void prepare(const glm::vec3* positions, const Rgb8* colors, size_t n_vertices, const LineParams& params,
                 const Frame& frame);
    // Draws band `b`, over whatever it already holds.
    void draw_band(int b, const Band& band) const;

    struct Fragment {
        int x, y;
        float w;
        uint32_t rgb;
    };

  private:
    std::vector<std::vector<Fragment>> bins_; // per band, in segment order
};

} // namespace sg::cpu
