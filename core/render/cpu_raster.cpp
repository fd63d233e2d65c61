#include "render/cpu_raster.h"

#include "render/cpu_raster_rows.h"

#include <algorithm>
#include <cmath>

namespace sg::cpu {

namespace {

using namespace raster_detail;

// Snap to 1/256 pixel with pixel (i, j)'s centre at (i, j) * kSub. Rounds half away from zero where
// llvmpipe rounds half to even: they differ only for a coordinate exactly between two steps.
inline int64_t snap(float v) {
    const double s = (double(v) - 0.5) * double(kSub);
    return int64_t(s + (s >= 0.0 ? 0.5 : -0.5));
}

void raster_rows_4(const Setup& s, const RasterState& st, const Band& band) {
    if (s.small)
        raster_rows<4, EdgeWalk<4>>(s, st, band);
    else
        raster_rows<4, EdgeSpan<4>>(s, st, band);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// The same loop eight lanes wide, for CPUs with AVX2 (chosen at run time, so the binary still runs on
// any x86-64): fewer groups per row, so fewer mispredicted loop exits (a third of the mispredictions
// on the scan mesh). No FMA: contracted multiply-adds would round differently; still, the planes are
// walked in steps of the lane count, so the two paths may differ in the last bit of a few pixels.
__attribute__((target("avx2"))) void raster_rows_8(const Setup& s, const RasterState& st, const Band& band) {
    if (s.small)
        raster_rows<8, EdgeWalk<8>>(s, st, band);
    else
        raster_rows<8, EdgeSpan<8>>(s, st, band);
}
// Initialised before main, possibly before libgcc's own CPU detection has run: ask it to run first.
const bool kHasAvx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
#else
void raster_rows_8(const Setup& s, const RasterState& st, const Band& band) {
    raster_rows_4(s, st, band);
}
const bool kHasAvx2 = false;
#endif

} // namespace

float face_light(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    static const glm::vec3 key = glm::normalize(glm::vec3(0.4f, 0.7f, 0.0f));
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    if (!(len > 0.0f)) return 0.55f;
    const glm::vec3 u = n / len;
    return 0.55f + 0.3f * std::fabs(u.z) + 0.15f * std::fabs(glm::dot(u, key));
}

void raster_triangle(const RasterVertex (&vin)[3], const glm::vec3* const (&face)[3], const RasterState& st,
                     const Band& band) {
    int64_t x[3], y[3];
    for (int k = 0; k < 3; ++k) {
        x[k] = snap(vin[k].x);
        y[k] = snap(vin[k].y);
    }
    int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area == 0) return;
    int o1 = 1, o2 = 2;
    if (area < 0) {
        std::swap(x[1], x[2]);
        std::swap(y[1], y[2]);
        std::swap(o1, o2);
        area = -area;
    }
    Setup s;
    s.xs = int(std::max<int64_t>(0, ceil_div(std::min({x[0], x[1], x[2]}), kSub)));
    s.xe = int(std::min<int64_t>(band.width - 1, floor_div(std::max({x[0], x[1], x[2]}), kSub)));
    s.ys = int(std::max<int64_t>(band.y0, ceil_div(std::min({y[0], y[1], y[2]}), kSub)));
    s.ye = int(std::min<int64_t>(band.y1 - 1, floor_div(std::max({y[0], y[1], y[2]}), kSub)));
    if (s.xs > s.xe || s.ys > s.ye) return;
    const RasterVertex &v0 = vin[0], &v1 = vin[o1], &v2 = vin[o2];

    // Edge k runs between the other two vertices; inside is E >= 0 on all three. Fill rule: a pixel
    // centre exactly on an edge belongs to the triangle on the edge's left or bottom in image rows, which
    // is llvmpipe's top-left rule on a GL framebuffer whose row 0 is the bottom.
    int64_t bound = 0;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const int64_t dx = x[b] - x[a], dy = y[b] - y[a];
        const bool owns = dy < 0 || (dy == 0 && dx < 0);
        s.e0[k] = -dy * (int64_t(s.xs) * kSub - x[a]) + dx * (int64_t(s.ys) * kSub - y[a]) - (owns ? 0 : 1);
        s.step_x[k] = -dy * kSub;
        s.step_y[k] = dx * kSub;
        // Largest |E| over the box, its groups rounded up to 8 lanes.
        bound = std::max(bound, std::abs(s.e0[k]) + std::abs(s.step_x[k]) * (s.xe - s.xs + 8) +
                                    std::abs(s.step_y[k]) * (s.ye - s.ys + 1));
    }
    // Walk the edges of small triangles; find exact spans per row for wide ones (and when values
    // outgrow 32 bits), where three divisions a row cost less than stepping every group.
    s.small = bound < (int64_t(1) << 30) && s.xe - s.xs < 32;

    // Planes from the snapped positions, relative to (xs, ys).
    const double px[3] = {double(x[0]) / kSub, double(x[1]) / kSub, double(x[2]) / kSub};
    const double py[3] = {double(y[0]) / kSub, double(y[1]) / kSub, double(y[2]) / kSub};
    const double inv_d = double(kSub) * double(kSub) / double(area);
    auto plane = [&](double(&out)[3], auto get) {
        const double q0 = v0.inv_w * get(v0), q1 = v1.inv_w * get(v1), q2 = v2.inv_w * get(v2);
        const double gx = ((q1 - q0) * (py[2] - py[0]) - (q2 - q0) * (py[1] - py[0])) * inv_d;
        const double gy = ((q2 - q0) * (px[1] - px[0]) - (q1 - q0) * (px[2] - px[0])) * inv_d;
        out[0] = q0 + gx * (s.xs - px[0]) + gy * (s.ys - py[0]);
        out[1] = gx;
        out[2] = gy;
    };
    const float light = face_light(*face[0], *face[1], *face[2]);
    plane(s.iw, [](const RasterVertex&) { return 1.0; });
    s.world_clip = std::max({face[0]->z, face[1]->z, face[2]->z}) > st.clip_z;
    s.per_pixel_color = st.texture && !(v0.color == v1.color && v1.color == v2.color);
    if (s.per_pixel_color) {
        plane(s.r, [&](const RasterVertex& v) { return double(v.color.x) * light; });
        plane(s.g, [&](const RasterVertex& v) { return double(v.color.y) * light; });
        plane(s.b, [&](const RasterVertex& v) { return double(v.color.z) * light; });
    }
    if (s.world_clip) plane(s.z, [](const RasterVertex& v) { return double(v.world_z); });
    const glm::vec3 c = st.texture ? v0.color * light : glm::vec3(0.62f * 255.0f * light);
    auto u8 = [](float v) { return uint32_t(std::min(v + 0.5f, 255.0f)); };
    s.flat_rgb = u8(c.x) | u8(c.y) << 8 | u8(c.z) << 16;
    // glPolygonOffset(1, 1) in window z, moved into 1/w: the slope term plus one depth step.
    s.offset = st.offset_units > 0.0f
                   ? float(std::max(std::fabs(s.iw[1]), std::fabs(s.iw[2]))) + st.offset_units
                   : 0.0f;
    if (kHasAvx2 && st.wide)
        raster_rows_8(s, st, band);
    else
        raster_rows_4(s, st, band);
}

} // namespace sg::cpu
