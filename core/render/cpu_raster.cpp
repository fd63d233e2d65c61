#include "render/cpu_raster.h"

#include "render/cpu_simd.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

// Vectors wider than SSE travel only between this file's always-inlined helpers, so how a non-AVX
// build would pass them to another translation unit does not matter.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SG_INLINE inline __attribute__((always_inline))

namespace sg::cpu {

namespace {

constexpr int64_t kSub = 256; // 1/256-pixel vertex snapping, as llvmpipe (FIXED_ORDER 8)

inline int64_t floor_div(int64_t a, int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}
inline int64_t ceil_div(int64_t a, int64_t b) {
    return -floor_div(-a, b);
}

// Snap to 1/256 pixel with pixel (i, j)'s centre at (i, j) * kSub. Rounds half away from zero where
// llvmpipe rounds half to even: they differ only for a coordinate exactly between two steps.
inline int64_t snap(float v) {
    const double s = (double(v) - 0.5) * double(kSub);
    return int64_t(s + (s >= 0.0 ? 0.5 : -0.5));
}

// A plane over pixel offsets from the bounding box corner, walked N pixels at a time: `v` holds the
// current group, `row` the first group of the current row. Tiny triangles have a row or two of one
// group each, so stepping is all adds.
template <int N> struct PlaneWalk {
    using F = typename Lanes<N>::f;
    F v{}, row{}, step_x{}, step_y{};
    PlaneWalk() = default;
    PlaneWalk(double a, double dx, double dy)
        : v(float(a) + float(dx) * __builtin_convertvector(Lanes<N>::index(), F)), row(v),
          step_x(F{} + float(N * dx)), step_y(F{} + float(dy)) {}
    SG_INLINE void next() { v += step_x; }
    SG_INLINE void next_row() { v = row += step_y; }
};

// The three edge functions over a group of N pixels, with lanes T: int32 when every value in the
// bounding box fits (small triangles, nearly all of a scan mesh), int64 otherwise (coordinates far off
// screen after near clipping make products beyond 32 bits).
template <int N, class V> struct EdgeWalk {
    V e[3]{}, row[3]{}, step_x[3]{}, step_y[3]{};
    EdgeWalk(const int64_t (&e0)[3], const int64_t (&sx)[3], const int64_t (&sy)[3]) {
        using T = std::remove_cvref_t<decltype(V{}[0])>;
        for (int k = 0; k < 3; ++k) {
            row[k] = e[k] = T(e0[k]) + T(sx[k]) * __builtin_convertvector(Lanes<N>::index(), V);
            step_x[k] = V{} + T(N * sx[k]);
            step_y[k] = V{} + T(sy[k]);
        }
    }
    SG_INLINE typename Lanes<N>::i inside() const {
        const V o = e[0] | e[1] | e[2];
        if constexpr (sizeof(o[0]) == 4) {
            return o >= 0;
        } else { // the sign of a 64-bit lane lives in its high half
            const auto h = (typename Lanes<N>::i2)o;
            if constexpr (N == 4)
                return __builtin_shufflevector(h, h, 1, 3, 5, 7) >= 0;
            else
                return __builtin_shufflevector(h, h, 1, 3, 5, 7, 9, 11, 13, 15) >= 0;
        }
    }
    SG_INLINE void next() {
        for (int k = 0; k < 3; ++k)
            e[k] += step_x[k];
    }
    SG_INLINE void next_row() {
        for (int k = 0; k < 3; ++k)
            e[k] = row[k] += step_y[k];
    }
};

template <int N> SG_INLINE bool any(typename Lanes<N>::i m) {
    if constexpr (N == 8) {
        const i4 lo = __builtin_shufflevector(m, m, 0, 1, 2, 3),
                 hi = __builtin_shufflevector(m, m, 4, 5, 6, 7);
        return any<4>(lo | hi);
    } else {
#if defined(__SSE2__)
        return __builtin_ia32_movmskps((f4)m) != 0;
#else
        return (m[0] | m[1] | m[2] | m[3]) != 0;
#endif
    }
}

template <int N> SG_INLINE typename Lanes<N>::u to_unorm8(typename Lanes<N>::f v) {
    using L = Lanes<N>;
    const typename L::f r = v + 0.5f;
    return (typename L::u) __builtin_convertvector(r < 255.0f ? r : 255.0f, typename L::i);
}

// One triangle, set up: bounding box, edge functions at its corner (xs, ys) with their steps, and
// planes of 1/w and of the attributes times 1/w (perspective-correct, as GL interpolates).
struct Setup {
    int xs, xe, ys, ye;
    int64_t e0[3], step_x[3], step_y[3];
    bool small;                           // every edge value in the box fits 32 bits
    double iw[3], r[3], g[3], b[3], z[3]; // planes: value at (xs, ys), step per pixel, step per row
    bool per_pixel_color, world_clip;
    uint32_t flat_rgb;
    float offset; // polygon offset in 1/w, 0 for none
};

template <int N, class V>
SG_INLINE void raster_rows(const Setup& s, const RasterState& st, const Band& band) {
    using L = Lanes<N>;
    using F = typename L::f;
    using I = typename L::i;
    using U = typename L::u;
    const I lane = L::index();
    EdgeWalk<N, V> e(s.e0, s.step_x, s.step_y);
    PlaneWalk<N> iw(s.iw[0], s.iw[1], s.iw[2]), r, g, b, z;
    if (s.per_pixel_color) {
        r = PlaneWalk<N>(s.r[0], s.r[1], s.r[2]);
        g = PlaneWalk<N>(s.g[0], s.g[1], s.g[2]);
        b = PlaneWalk<N>(s.b[0], s.b[1], s.b[2]);
    }
    if (s.world_clip) z = PlaneWalk<N>(s.z[0], s.z[1], s.z[2]);
    for (int y = s.ys; y <= s.ye; ++y) {
        uint32_t* const rgb_row = band.rgb_row(y);
        for (int xg = s.xs; xg <= s.xe; xg += N) {
            I keep = e.inside() & (lane + xg <= s.xe);
            const F inv_w = iw.v;
            F cr{}, cg{}, cb{}, wz{};
            if (s.per_pixel_color) {
                cr = r.v;
                cg = g.v;
                cb = b.v;
                r.next();
                g.next();
                b.next();
            }
            if (s.world_clip) {
                wz = z.v;
                z.next();
            }
            iw.next();
            e.next();
            if (!any<N>(keep)) continue;
            const F w = 1.0f / inv_w;
            keep &= w <= st.far_plane;
            if (s.world_clip) keep &= wz * w <= st.clip_z;
            F tested = w;
            if (s.offset > 0.0f) tested = 1.0f / (inv_w - s.offset);
            const size_t i = band.pixel(xg, y);
            const bool whole = xg + N <= band.width; // else the group would run past the row
            U cur;
            if (whole) {
                cur = load<U>(band.test + i);
            } else {
                for (int k = 0; k < N; ++k)
                    cur[k] = xg + k < band.width ? std::bit_cast<uint32_t>(band.test[i + k]) : 0u;
            }
            keep &= nearer_lanes((U)tested, cur);
            if (!any<N>(keep)) continue;
            const U rgb = s.per_pixel_color
                              ? to_unorm8<N>(cr * w) | to_unorm8<N>(cg * w) << 8 | to_unorm8<N>(cb * w) << 16
                              : U{} + s.flat_rgb;
            if (whole) {
                store(band.test + i, keep ? (U)tested : cur);
                store(band.depth + i, keep ? (U)w : load<U>(band.depth + i));
                store(rgb_row + xg, keep ? rgb : load<U>(rgb_row + xg));
                continue;
            }
            for (int k = 0; k < N; ++k)
                if (keep[k]) {
                    band.test[i + k] = tested[k];
                    band.depth[i + k] = w[k];
                    rgb_row[xg + k] = rgb[k];
                }
        }
        e.next_row();
        iw.next_row();
        if (s.per_pixel_color) {
            r.next_row();
            g.next_row();
            b.next_row();
        }
        if (s.world_clip) z.next_row();
    }
}

void raster_rows_4(const Setup& s, const RasterState& st, const Band& band) {
    if (s.small)
        raster_rows<4, i4>(s, st, band);
    else
        raster_rows<4, Lanes<4>::l>(s, st, band);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// The same loop eight lanes wide, for CPUs with AVX2 (chosen at run time, so the binary still runs on
// any x86-64): fewer groups per row, so fewer mispredicted loop exits (a third of the mispredictions
// on the scan mesh). No FMA: contracted multiply-adds would round differently; still, the planes are
// walked in steps of the lane count, so the two paths may differ in the last bit of a few pixels.
__attribute__((target("avx2"))) void raster_rows_8(const Setup& s, const RasterState& st, const Band& band) {
    if (s.small)
        raster_rows<8, Lanes<8>::i>(s, st, band);
    else
        raster_rows<8, Lanes<8>::l>(s, st, band);
}
const bool kHasAvx2 = __builtin_cpu_supports("avx2");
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
    s.small = bound < (int64_t(1) << 30);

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
