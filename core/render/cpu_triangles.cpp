#include "render/cpu_triangles.h"

#include "render/cpu_raster.h"

#include <glm/gtc/matrix_access.hpp>

#include <algorithm>
#include <cmath>

namespace sg::cpu {

namespace {

constexpr uint32_t kClipBit = 0x80000000u;

inline int floor_i(float v) {
    const int i = int(v);
    return i - (v < float(i));
}

// A vertex in view space (x, y, depth), for clipping against the near plane.
struct ViewVertex {
    glm::vec3 view;
    glm::vec3 color;
    float world_z;
};

// Per-frame constants shared by the passes.
struct Setup {
    const TriangleInput& in;
    const TriangleParams& p;
    const Frame& t;
    glm::vec4 row_x, row_y, row_z;
    float half_w, half_h;
    float depth_k; // K * near, where window z = K (1 - near / w): converts polygon offset units

    Setup(const TriangleInput& in, const TriangleParams& p, const Frame& t)
        : in(in), p(p), t(t), row_x(glm::row(p.view, 0)), row_y(glm::row(p.view, 1)),
          row_z(glm::row(p.view, 2)), half_w(0.5f * float(t.width)), half_h(0.5f * float(t.height)),
          depth_k(p.far_plane / (p.far_plane - p.near_plane) * p.near_plane) {}

    [[nodiscard]] glm::uvec3 face(size_t i) const {
        return in.faces ? in.faces[i] : glm::uvec3(uint32_t(3 * i), uint32_t(3 * i + 1), uint32_t(3 * i + 2));
    }
    [[nodiscard]] TriangleRaster::ScreenVertex project(const glm::vec3& pos) const {
        const glm::vec4 h(pos, 1.0f);
        const float w = -glm::dot(row_z, h);
        return project_view({glm::dot(row_x, h), glm::dot(row_y, h), w});
    }
    [[nodiscard]] TriangleRaster::ScreenVertex project_view(const glm::vec3& v) const {
        const float inv_w = 1.0f / v.z;
        return {p.p00 * v.x * inv_w * half_w + half_w,
                float(t.height) - (p.p11 * v.y * inv_w * half_h + half_h), inv_w, v.z};
    }
    [[nodiscard]] ViewVertex view_vertex(uint32_t i) const {
        const glm::vec4 h(in.positions[i], 1.0f);
        return {{glm::dot(row_x, h), glm::dot(row_y, h), -glm::dot(row_z, h)},
                glm::vec3(in.colors[i]),
                in.positions[i].z};
    }
};

// Sutherland-Hodgman against w >= near: a triangle becomes at most a quad.
int clip_near(const ViewVertex in[3], float near_plane, ViewVertex out[4]) {
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const ViewVertex &a = in[i], &b = in[(i + 1) % 3];
        const float da = a.view.z - near_plane, db = b.view.z - near_plane;
        if (da >= 0.0f) out[n++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) {
            const float s = da / (da - db);
            out[n++] = {glm::mix(a.view, b.view, s), glm::mix(a.color, b.color, s),
                        a.world_z + (b.world_z - a.world_z) * s};
        }
    }
    return n;
}

RasterVertex raster_vertex(const TriangleRaster::ScreenVertex& s, const glm::vec3& color, float world_z) {
    return {s.x, s.y, s.inv_w, color, world_z};
}

// Rows [y0, y1] a triangle may cover, conservatively (the rasteriser decides exactly).
struct RowSpan {
    int y0, y1;
};

size_t chunk_count(size_t n) {
    return std::clamp<size_t>(n / 8192, 1, 64);
}

} // namespace

void TriangleRaster::prepare(const TriangleInput& in, const TriangleParams& p, const Frame& frame,
                             ThreadPool& pool) {
    in_ = in;
    params_ = p;
    frame_ = frame;
    const Setup f(in_, params_, frame_);
    const Frame& t = frame_;
    const size_t nv = in.n_vertices, nt = in.n_triangles;
    bands_ = size_t(t.bands());

    screen_.resize(nv);
    const size_t vchunks = chunk_count(nv);
    pool.parallel_for(vchunks, [&](size_t c) {
        for (size_t i = nv * c / vchunks, end = nv * (c + 1) / vchunks; i < end; ++i)
            screen_[i] = f.project(in.positions[i]);
    });

    // Screen rows of a triangle after near clipping; false when nothing of it can show.
    auto rows_of = [&](const glm::uvec3& fc, bool& clip, RowSpan& rows) {
        const glm::vec3* pos = in.positions;
        if (std::min({pos[fc.x].z, pos[fc.y].z, pos[fc.z].z}) > p.clip_z) return false;
        const ScreenVertex* s[3] = {&screen_[fc.x], &screen_[fc.y], &screen_[fc.z]};
        if (std::min({s[0]->w, s[1]->w, s[2]->w}) > p.far_plane) return false;
        clip = std::min({s[0]->w, s[1]->w, s[2]->w}) < p.near_plane;
        float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
        auto grow = [&](float x, float y) {
            lo_x = std::min(lo_x, x);
            hi_x = std::max(hi_x, x);
            lo_y = std::min(lo_y, y);
            hi_y = std::max(hi_y, y);
        };
        if (!clip) {
            for (const ScreenVertex* v : s)
                grow(v->x, v->y);
        } else {
            const ViewVertex tri[3] = {f.view_vertex(fc.x), f.view_vertex(fc.y), f.view_vertex(fc.z)};
            ViewVertex poly[4];
            const int n = clip_near(tri, p.near_plane, poly);
            if (n < 3) return false;
            for (int k = 0; k < n; ++k) {
                const ScreenVertex v = f.project_view(poly[k].view);
                grow(v.x, v.y);
            }
        }
        rows = {std::max(0, floor_i(lo_y - 0.5f)), std::min(t.height - 1, floor_i(hi_y - 0.5f) + 1)};
        const int x0 = floor_i(lo_x - 0.5f), x1 = floor_i(hi_x - 0.5f) + 1;
        return rows.y0 <= rows.y1 && x1 >= 0 && x0 < t.width;
    };

    chunks_ = chunk_count(nt);
    if (bins_.size() < chunks_ * bands_) bins_.resize(chunks_ * bands_);
    pool.parallel_for(chunks_, [&](size_t c) {
        std::vector<uint32_t>* bins = &bins_[c * bands_];
        for (size_t b = 0; b < bands_; ++b)
            bins[b].clear();
        for (size_t i = nt * c / chunks_, end = nt * (c + 1) / chunks_; i < end; ++i) {
            bool clip = false;
            RowSpan rows{};
            if (!rows_of(f.face(i), clip, rows)) continue;
            const uint32_t entry = uint32_t(i) | (clip ? kClipBit : 0u);
            for (int b = rows.y0 / kBandRows, b1 = rows.y1 / kBandRows; b <= b1; ++b)
                bins[b].push_back(entry);
        }
    });
}

bool TriangleRaster::band_empty(int b) const {
    for (size_t c = 0; c < chunks_; ++c)
        if (!bins_[c * bands_ + size_t(b)].empty()) return false;
    return true;
}

void TriangleRaster::draw_band(int b, const Band& band) const {
    const Setup f(in_, params_, frame_);
    RasterState st;
    st.far_plane = params_.far_plane;
    st.clip_z = params_.clip_z;
    st.texture = params_.texture;
    st.wide = params_.wide_vectors;
    st.offset_units = params_.polygon_offset ? float(0x1p-24 / f.depth_k) : 0.0f;
    const TriangleInput& in = in_;
    // Chunks in order, each in triangle order: the draw order of GL, whichever thread binned them.
    for (size_t c = 0; c < chunks_; ++c)
        for (const uint32_t entry : bins_[c * bands_ + size_t(b)]) {
            const size_t i = entry & ~kClipBit;
            const glm::uvec3 fc = f.face(i);
            const glm::vec3 *pa = &in.positions[fc.x], *pb = &in.positions[fc.y], *pc = &in.positions[fc.z];
            const glm::vec3* const face[3] = {pa, pb, pc};
            if (!(entry & kClipBit)) {
                const RasterVertex rv[3] = {raster_vertex(screen_[fc.x], glm::vec3(in.colors[fc.x]), pa->z),
                                            raster_vertex(screen_[fc.y], glm::vec3(in.colors[fc.y]), pb->z),
                                            raster_vertex(screen_[fc.z], glm::vec3(in.colors[fc.z]), pc->z)};
                raster_triangle(rv, face, st, band);
                continue;
            }
            const ViewVertex tri[3] = {f.view_vertex(fc.x), f.view_vertex(fc.y), f.view_vertex(fc.z)};
            ViewVertex poly[4];
            const int n = clip_near(tri, params_.near_plane, poly);
            RasterVertex rp[4];
            for (int k = 0; k < n; ++k)
                rp[k] = raster_vertex(f.project_view(poly[k].view), poly[k].color, poly[k].world_z);
            for (int k = 1; k + 1 < n; ++k) {
                const RasterVertex fan[3] = {rp[0], rp[k], rp[k + 1]};
                raster_triangle(fan, face, st, band);
            }
        }
}

} // namespace sg::cpu
