#include "render/cpu_lines.h"
#include "render/cpu_round.h"

#include <glm/gtc/matrix_access.hpp>

#include <cmath>

namespace sg::cpu {

void LineRaster::prepare(const glm::vec3* positions, const Rgb8* colors, size_t n_vertices,
                         const LineParams& p, const Frame& t) {
    const glm::vec4 rx = glm::row(p.view, 0), ry = glm::row(p.view, 1), rz = glm::row(p.view, 2);
    const float hw = 0.5f * float(t.width), hh = 0.5f * float(t.height);
    bins_.resize(size_t(t.bands()));
    for (auto& b : bins_)
        b.clear();

    for (size_t s = 0; s + 1 < n_vertices; s += 2) {
        glm::vec3 v[2];
        for (int k = 0; k < 2; ++k) {
            const glm::vec4 h(positions[s + k], 1.0f);
            v[k] = {glm::dot(rx, h), glm::dot(ry, h), -glm::dot(rz, h)};
        }
        if (v[0].z < p.near_plane && v[1].z < p.near_plane) continue;
        for (int k = 0; k < 2; ++k) // clip to the near plane
            if (v[k].z < p.near_plane) {
                const glm::vec3& o = v[1 - k];
                v[k] = glm::mix(o, v[k], (o.z - p.near_plane) / (o.z - v[k].z));
            }
        const uint32_t rgb = p.texture ? pack_rgb(colors[s]) : pack_rgb(Rgb8(158));
        float x[2], y[2], iw[2];
        for (int k = 0; k < 2; ++k) {
            iw[k] = 1.0f / v[k].z;
            x[k] = p.p00 * v[k].x * iw[k] * hw + hw;
            y[k] = float(t.height) - (p.p11 * v[k].y * iw[k] * hh + hh);
        }
        const bool x_major = std::fabs(x[1] - x[0]) >= std::fabs(y[1] - y[0]);
        // Major axis a, minor axis m; walk the pixel centres of the major axis in [start, end).
        const float* a = x_major ? x : y;
        const float* m = x_major ? y : x;
        const int lo = a[0] <= a[1] ? 0 : 1, hi = 1 - lo;
        const float len = a[hi] - a[lo];
        if (!(len > 0.0f)) continue;
        const int limit_a = x_major ? t.width : t.height, limit_m = x_major ? t.height : t.width;
        const int i0 = std::max(0, ceil_i(a[lo] - 0.5f)),
                  i1 = std::min(limit_a - 1, ceil_i(a[hi] - 0.5f) - 1);
        for (int i = i0; i <= i1; ++i) {
            const float u = (float(i) + 0.5f - a[lo]) / len;
            const int j = floor_i(m[lo] + (m[hi] - m[lo]) * u);
            if (j < 0 || j >= limit_m) continue;
            const float w = 1.0f / (iw[lo] + (iw[hi] - iw[lo]) * u);
            if (w > p.far_plane) continue;
            const int px = x_major ? i : j, py = x_major ? j : i;
            bins_[size_t(py / kBandRows)].push_back({px, py, w, rgb});
        }
    }
}

void LineRaster::draw_band(int b, const Band& band) const {
    for (const Fragment& f : bins_[size_t(b)]) {
        const size_t i = band.pixel(f.x, f.y);
        if (!nearer(std::bit_cast<uint32_t>(f.w), band.test[i])) continue;
        band.test[i] = f.w;
        band.depth[i] = f.w;
        band.rgb_row(f.y)[f.x] = f.rgb;
    }
}

} // namespace sg::cpu
