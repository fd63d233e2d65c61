#include "render/cpu_raster.h"

#include "render/cpu_simd.h"

#include <algorithm>
#include <cmath>

namespace sg::cpu {

namespace {

constexpr int64_t kSub = 256; // 1/256-pixel vertex snapping, as llvmpipe (FIXED_ORDER 8)

typedef int64_t i2 __attribute__((vector_size(16)));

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

// An attribute as a plane over pixel offsets (fx, fy) from the bounding box corner.
struct Plane {
    float a = 0, dx = 0, dy = 0;
};

// A plane walked four pixels at a time: `v` holds the current four pixels, `row` the first four of the
// current row. Tiny triangles have a row or two of one group each, so stepping is all adds.
struct PlaneWalk {
    f4 v{}, row{}, step_x{}, step_y{};
    PlaneWalk() = default;
    explicit PlaneWalk(const Plane& p)
        : v(p.a + p.dx * __builtin_convertvector(kLane, f4)), row(v), step_x(f4{} + 4.0f * p.dx),
          step_y(f4{} + p.dy) {}
    void next() { v += step_x; }
    void next_row() {
        row += step_y;
        v = row;
    }
};

// Edge values of four adjacent pixels, 64-bit: coordinates far off screen (after near clipping) make
// products beyond 32 bits.
struct Edge4 {
    i2 lo, hi;
    void add(int64_t d) {
        lo += d;
        hi += d;
    }
};
inline i4 inside(const Edge4& a, const Edge4& b, const Edge4& c) {
    const i4 lo = (i4)(a.lo | b.lo | c.lo), hi = (i4)(a.hi | b.hi | c.hi);
    return __builtin_shufflevector(lo, hi, 1, 3, 5, 7) >= 0; // the sign lives in the high halves
}

inline u4 to_unorm8(f4 v) {
    const f4 r = v + 0.5f;
    return (u4) __builtin_convertvector(r < 255.0f ? r : 255.0f, i4);
}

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
    const int xs = int(std::max<int64_t>(0, ceil_div(std::min({x[0], x[1], x[2]}), kSub)));
    const int xe = int(std::min<int64_t>(band.width - 1, floor_div(std::max({x[0], x[1], x[2]}), kSub)));
    const int ys = int(std::max<int64_t>(band.y0, ceil_div(std::min({y[0], y[1], y[2]}), kSub)));
    const int ye = int(std::min<int64_t>(band.y1 - 1, floor_div(std::max({y[0], y[1], y[2]}), kSub)));
    if (xs > xe || ys > ye) return;
    const RasterVertex* v[3] = {&vin[0], &vin[o1], &vin[o2]};
    const float light = face_light(*face[0], *face[1], *face[2]);
    const bool world_clip = std::max({face[0]->z, face[1]->z, face[2]->z}) > st.clip_z;

    // Edge k runs between the other two vertices; inside is E >= 0 on all three. Fill rule: a pixel
    // centre exactly on an edge belongs to the triangle on the edge's left or bottom in image rows, which
    // is llvmpipe's top-left rule on a GL framebuffer whose row 0 is the bottom.
    Edge4 e_row[3];
    int64_t step_x[3], step_y[3];
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const int64_t dx = x[b] - x[a], dy = y[b] - y[a];
        const bool owns = dy < 0 || (dy == 0 && dx < 0);
        const int64_t e =
            -dy * (int64_t(xs) * kSub - x[a]) + dx * (int64_t(ys) * kSub - y[a]) - (owns ? 0 : 1);
        step_x[k] = -dy * kSub;
        step_y[k] = dx * kSub;
        e_row[k] = {i2{e, e + step_x[k]}, i2{e + 2 * step_x[k], e + 3 * step_x[k]}};
    }

    // Planes of 1/w and of the attributes times 1/w, from the snapped positions, relative to (xs, ys).
    const double px[3] = {double(x[0]) / kSub, double(x[1]) / kSub, double(x[2]) / kSub};
    const double py[3] = {double(y[0]) / kSub, double(y[1]) / kSub, double(y[2]) / kSub};
    const double inv_d = double(kSub) * double(kSub) / double(area);
    auto plane = [&](double q0, double q1, double q2) {
        const double gx = ((q1 - q0) * (py[2] - py[0]) - (q2 - q0) * (py[1] - py[0])) * inv_d;
        const double gy = ((q2 - q0) * (px[1] - px[0]) - (q1 - q0) * (px[2] - px[0])) * inv_d;
        return Plane{float(q0 + gx * (xs - px[0]) + gy * (ys - py[0])), float(gx), float(gy)};
    };
    auto attr_plane = [&](auto get) {
        return plane(double(v[0]->inv_w) * get(*v[0]), double(v[1]->inv_w) * get(*v[1]),
                     double(v[2]->inv_w) * get(*v[2]));
    };
    const Plane iw = attr_plane([](const RasterVertex&) { return 1.0; });
    const bool flat = v[0]->color == v[1]->color && v[1]->color == v[2]->color;
    const bool per_pixel_color = st.texture && !flat;
    Plane cr, cg, cb, wz;
    if (per_pixel_color) {
        cr = attr_plane([&](const RasterVertex& r) { return double(r.color.x) * light; });
        cg = attr_plane([&](const RasterVertex& r) { return double(r.color.y) * light; });
        cb = attr_plane([&](const RasterVertex& r) { return double(r.color.z) * light; });
    }
    if (world_clip) wz = attr_plane([](const RasterVertex& r) { return double(r.world_z); });
    const glm::vec3 fc = st.texture ? v[0]->color * light : glm::vec3(0.62f * 255.0f * light);
    const f4 flat_c = {fc.x, fc.y, fc.z, 0.0f};
    const u4 flat_u = to_unorm8(flat_c);
    const u4 flat_rgb = u4{} + (flat_u[0] | flat_u[1] << 8 | flat_u[2] << 16);
    // glPolygonOffset(1, 1) in window z, moved into 1/w: the slope term plus one depth step.
    const float offset =
        st.offset_units > 0.0f ? std::max(std::fabs(iw.dx), std::fabs(iw.dy)) + st.offset_units : 0.0f;

    PlaneWalk p_iw(iw), p_r, p_g, p_b, p_z;
    if (per_pixel_color) {
        p_r = PlaneWalk(cr);
        p_g = PlaneWalk(cg);
        p_b = PlaneWalk(cb);
    }
    if (world_clip) p_z = PlaneWalk(wz);
    for (int yy = ys; yy <= ye; ++yy) {
        Edge4 e[3] = {e_row[0], e_row[1], e_row[2]};
        uint32_t* const rgb_row = band.rgb_row(yy);
        for (int xg = xs; xg <= xe; xg += 4) {
            const i4 xl = kLane + xg;
            i4 keep = inside(e[0], e[1], e[2]) & (xl <= xe);
            const f4 inv_w = p_iw.v;
            f4 r, g, bl, z;
            if (per_pixel_color) {
                r = p_r.v;
                g = p_g.v;
                bl = p_b.v;
                p_r.next();
                p_g.next();
                p_b.next();
            }
            if (world_clip) {
                z = p_z.v;
                p_z.next();
            }
            p_iw.next();
            for (int k = 0; k < 3; ++k)
                e[k].add(4 * step_x[k]);
            if (!bits(keep)) continue;
            const f4 w = 1.0f / inv_w;
            keep &= w <= st.far_plane;
            if (world_clip) keep &= z * w <= st.clip_z;
            const f4 tested = offset > 0.0f ? 1.0f / (inv_w - offset) : w;
            const size_t i = band.pixel(xg, yy);
            const bool whole = xg + 4 <= band.width; // else the vector would run past the row
            u4 cur_test;
            if (whole) {
                cur_test = load_u4(band.test + i);
            } else {
                for (int k = 0; k < 4; ++k)
                    cur_test[k] = xg + k < band.width ? std::bit_cast<uint32_t>(band.test[i + k]) : 0u;
            }
            keep &= nearer4((u4)tested, cur_test);
            if (!bits(keep)) continue;
            const u4 rgb = per_pixel_color
                               ? to_unorm8(r * w) | to_unorm8(g * w) << 8 | to_unorm8(bl * w) << 16
                               : flat_rgb;
            if (whole) {
                store_u4(band.test + i, keep ? (u4)tested : cur_test);
                store_u4(band.depth + i, keep ? (u4)w : load_u4(band.depth + i));
                store_u4(rgb_row + xg, keep ? rgb : load_u4(rgb_row + xg));
                continue;
            }
            for (int k = 0; k < 4; ++k)
                if (keep[k]) {
                    band.test[i + k] = tested[k];
                    band.depth[i + k] = w[k];
                    rgb_row[xg + k] = rgb[k];
                }
        }
        for (int k = 0; k < 3; ++k)
            e_row[k].add(step_y[k]);
        p_iw.next_row();
        if (per_pixel_color) {
            p_r.next_row();
            p_g.next_row();
            p_b.next_row();
        }
        if (world_clip) p_z.next_row();
    }
}

} // namespace sg::cpu
