#pragma once
// The fragment loop of the CPU triangle rasteriser (included by cpu_raster.cpp only, where it is
// compiled once with four lanes and once, for AVX2, with eight): coverage from the integer edge
// functions, then the fragment stage of shaders/mesh.frag.glsl: perspective-correct colour and view
// depth, ceiling-cut discard, depth test, writes.
#include "render/cpu_raster.h"
#include "render/cpu_simd.h"

#include <algorithm>

// Vectors wider than SSE travel only between these always-inlined helpers and their one includer, so
// how a non-AVX build would pass them to another translation unit does not matter.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SG_INLINE inline __attribute__((always_inline))

namespace sg::cpu::raster_detail {

constexpr int64_t kSub = 256; // 1/256-pixel vertex snapping, as llvmpipe (FIXED_ORDER 8)

inline int64_t floor_div(int64_t a, int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}
inline int64_t ceil_div(int64_t a, int64_t b) {
    return -floor_div(-a, b);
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
    SG_INLINE void seek(int group) { v = row + float(group) * step_x; } // from the row's first group
    SG_INLINE void next_row() { v = row += step_y; }
};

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

// Coverage of a small triangle (every edge value in its box fits 32 bits: nearly all of a scan mesh):
// the three edge functions stepped over groups of N pixels, one lane per pixel.
template <int N> struct EdgeWalk {
    using I = typename Lanes<N>::i;
    I e[3]{}, row[3]{}, step_x[3]{}, step_y[3]{};
    int groups = 0; // per row
    explicit EdgeWalk(const Setup& s) : groups((s.xe - s.xs) / N + 1) {
        for (int k = 0; k < 3; ++k) {
            row[k] = e[k] = int32_t(s.e0[k]) + int32_t(s.step_x[k]) * Lanes<N>::index();
            step_x[k] = I{} + int32_t(N * s.step_x[k]);
            step_y[k] = I{} + int32_t(s.step_y[k]);
        }
    }
    SG_INLINE void row_groups(int, int& first, int& last) const {
        first = 0;
        last = groups - 1;
    }
    SG_INLINE I inside(int) const { return (e[0] | e[1] | e[2]) >= 0; }
    SG_INLINE void next() {
        for (int k = 0; k < 3; ++k)
            e[k] += step_x[k];
    }
    SG_INLINE void next_row() {
        for (int k = 0; k < 3; ++k)
            e[k] = row[k] += step_y[k];
    }
};

// Coverage of a large triangle: per row, the exact pixel span where all three 64-bit edge functions
// are >= 0 (three divisions a row, nothing per pixel; these rows are long).
template <int N> struct EdgeSpan {
    using I = typename Lanes<N>::i;
    const Setup& s;
    int64_t lo = 0, hi = -1;
    explicit EdgeSpan(const Setup& setup) : s(setup) {}
    SG_INLINE void row_groups(int y, int& first, int& last) {
        lo = s.xs;
        hi = s.xe;
        for (int k = 0; k < 3; ++k) {
            const int64_t e = s.e0[k] + s.step_y[k] * (y - s.ys), sx = s.step_x[k];
            if (sx > 0)
                lo = std::max(lo, s.xs + ceil_div(-e, sx));
            else if (sx < 0)
                hi = std::min(hi, s.xs + floor_div(e, -sx));
            else if (e < 0)
                hi = lo - 1;
        }
        first = lo <= hi ? int((lo - s.xs) / N) : 1;
        last = lo <= hi ? int((hi - s.xs) / N) : 0;
    }
    SG_INLINE I inside(int xg) const {
        const I x = Lanes<N>::index() + xg;
        return (x >= int32_t(lo)) & (x <= int32_t(hi));
    }
    SG_INLINE void next() {}
    SG_INLINE void next_row() {}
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

template <int N, class Edges>
SG_INLINE void raster_rows(const Setup& s, const RasterState& st, const Band& band) {
    using L = Lanes<N>;
    using F = typename L::f;
    using I = typename L::i;
    using U = typename L::u;
    const I lane = L::index();
    Edges e(s);
    PlaneWalk<N> iw(s.iw[0], s.iw[1], s.iw[2]), r, g, b, z;
    if (s.per_pixel_color) {
        r = PlaneWalk<N>(s.r[0], s.r[1], s.r[2]);
        g = PlaneWalk<N>(s.g[0], s.g[1], s.g[2]);
        b = PlaneWalk<N>(s.b[0], s.b[1], s.b[2]);
    }
    if (s.world_clip) z = PlaneWalk<N>(s.z[0], s.z[1], s.z[2]);
    for (int y = s.ys; y <= s.ye; ++y) {
        uint32_t* const rgb_row = band.rgb_row(y);
        int first, last;
        e.row_groups(y, first, last);
        if (first > 0) {
            iw.seek(first);
            if (s.per_pixel_color) {
                r.seek(first);
                g.seek(first);
                b.seek(first);
            }
            if (s.world_clip) z.seek(first);
        }
        for (int xg = s.xs + first * N; xg <= s.xs + last * N; xg += N) {
            I keep = e.inside(xg) & (lane + xg <= s.xe);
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

} // namespace sg::cpu::raster_detail
