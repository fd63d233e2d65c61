#include "synth/surface.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace sg::synth {

namespace {
float luma(const glm::vec3& c) {
    return 0.299f * c.x + 0.587f * c.y + 0.114f * c.z;
}

Rgb8 to_rgb8(const glm::vec3& c) {
    const glm::vec3 v = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
    return Rgb8(uint8_t(v.x), uint8_t(v.y), uint8_t(v.z));
}

bool visible(const Instance& inst, const ObjTriangle& t) {
    return inst.model->materials[size_t(t.material)].opacity >= kMinOpacity;
}

glm::vec2 uv_at(const Model& m, const ObjTriangle& t, const glm::vec3& b) {
    glm::vec2 uv(0.0f);
    for (int i = 0; i < 3; ++i)
        if (t.vt[i] >= 0) uv += b[i] * m.uvs[size_t(t.vt[i])];
    return uv;
}

struct CellKey {
    int64_t x, y, z;
    uint32_t rgb; // exact-duplicate merging must not join differently coloured corners
    bool operator==(const CellKey&) const = default;
};
struct CellHash {
    size_t operator()(const CellKey& k) const {
        uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full ^
                     uint64_t(k.z) * 0x165667B19E3779F9ull ^ k.rgb;
        return size_t(h ^ (h >> 29));
    }
};
} // namespace

glm::vec3 Instance::to_world(const glm::vec3& p) const {
    glm::vec3 r = p;
    for (int i = 0; i < ((yaw % 4) + 4) % 4; ++i)
        r = glm::vec3(-r.y, r.x, r.z);
    return r + origin;
}

Box Instance::box() const {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const auto& t : model->triangles)
        for (uint32_t v : t.v) {
            const glm::vec3 w = to_world(model->positions[v]);
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    return Box::from_min_max(lo, hi);
}

glm::vec3 Instance::color_at(const ObjTriangle& t, const glm::vec3& bary) const {
    const Material& mat = model->materials[size_t(t.material)];
    glm::vec3 c = mat.texture ? mat.texture->sample(uv_at(*model, t, bary)) : mat.kd;
    if (size_t(t.material) < tint.size() && tint[size_t(t.material)]) {
        // Keep the texture's light and dark (weave, grain) around the new colour.
        const float ref = std::max(0.05f, luma(mat.mean_color()));
        c = *tint[size_t(t.material)] * glm::clamp(luma(c) / ref, 0.6f, 1.4f);
    }
    return glm::clamp(c, 0.0f, 1.0f);
}

double surface_area(const Instance& inst) {
    double area = 0.0;
    const auto& p = inst.model->positions;
    for (const auto& t : inst.model->triangles)
        if (visible(inst, t))
            area += 0.5 * double(glm::length(glm::cross(p[t.v[1]] - p[t.v[0]], p[t.v[2]] - p[t.v[0]])));
    return area;
}

void sample_surface(const Instance& inst, double density_per_m2, Rng& rng, PointCloud& out) {
    const auto& p = inst.model->positions;
    for (const auto& t : inst.model->triangles) {
        if (!visible(inst, t)) continue;
        const glm::vec3 a = p[t.v[0]], b = p[t.v[1]], c = p[t.v[2]];
        const double area = 0.5 * double(glm::length(glm::cross(b - a, c - a)));
        // Stochastic rounding keeps the expected count exactly area * density for tiny triangles too.
        const double expected = area * density_per_m2;
        const auto n = size_t(std::floor(expected + rng.uniform()));
        for (size_t i = 0; i < n; ++i) {
            const float r1 = float(std::sqrt(rng.uniform())), r2 = float(rng.uniform());
            const glm::vec3 bary(1.0f - r1, r1 * (1.0f - r2), r1 * r2);
            out.positions.push_back(inst.to_world(bary.x * a + bary.y * b + bary.z * c));
            out.colors.push_back(to_rgb8(inst.color_at(t, bary)));
        }
    }
}

void bake_mesh(const Instance& inst, const BakeOptions& opt, Mesh& mesh) {
    const Model& m = *inst.model;
    std::unordered_map<CellKey, uint32_t, CellHash> index;
    std::vector<glm::dvec3> sum;
    std::vector<glm::u64vec3> color_sum;
    std::vector<uint32_t> count;
    const uint32_t base = uint32_t(mesh.positions.size());
    auto vertex = [&](const glm::vec3& local, const glm::vec3& color) {
        const glm::vec3 w = inst.to_world(local);
        const Rgb8 c8 = to_rgb8(color);
        CellKey key;
        if (opt.cluster_cell > 0.0f) {
            const glm::vec3 q = glm::floor(w / opt.cluster_cell);
            key = {int64_t(q.x), int64_t(q.y), int64_t(q.z), 0};
        } else {
            int32_t bits[3];
            std::memcpy(bits, &w, sizeof bits);
            key = {bits[0], bits[1], bits[2], uint32_t(c8.x) << 16 | uint32_t(c8.y) << 8 | c8.z};
        }
        auto [it, added] = index.emplace(key, uint32_t(sum.size()));
        if (added) {
            sum.emplace_back(0.0);
            color_sum.emplace_back(0);
            count.push_back(0);
        }
        sum[it->second] += glm::dvec3(w);
        color_sum[it->second] += glm::u64vec3(c8);
        ++count[it->second];
        return base + it->second;
    };
    auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
        if (a != b && b != c && a != c) mesh.faces.emplace_back(a, b, c);
    };
    for (const auto& t : m.triangles) {
        if (!visible(inst, t)) continue;
        const glm::vec3 p[3] = {m.positions[t.v[0]], m.positions[t.v[1]], m.positions[t.v[2]]};
        const bool textured = m.materials[size_t(t.material)].texture != nullptr;
        const float edge =
            std::max({glm::length(p[1] - p[0]), glm::length(p[2] - p[1]), glm::length(p[0] - p[2])});
        const int n = textured ? std::clamp(int(std::ceil(edge / opt.max_textured_edge)), 1, 16) : 1;
        // Split into n² triangles on a barycentric grid; corner (i, j) has weights (n-i-j, i, j)/n.
        std::vector<uint32_t> ids(size_t((n + 1) * (n + 2) / 2));
        auto id_at = [&](int i, int j) -> uint32_t& {
            return ids[size_t(j * (n + 1) - j * (j - 1) / 2 + i)];
        };
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i + j <= n; ++i) {
                const glm::vec3 b(float(n - i - j) / float(n), float(i) / float(n), float(j) / float(n));
                id_at(i, j) = vertex(b.x * p[0] + b.y * p[1] + b.z * p[2], inst.color_at(t, b));
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + j < n; ++i) {
                emit(id_at(i, j), id_at(i + 1, j), id_at(i, j + 1));
                if (i + j + 1 < n) emit(id_at(i + 1, j), id_at(i + 1, j + 1), id_at(i, j + 1));
            }
    }
    for (size_t i = 0; i < sum.size(); ++i) {
        mesh.positions.push_back(glm::vec3(sum[i] / double(count[i])));
        const glm::u64vec3 c = (color_sum[i] + uint64_t(count[i] / 2)) / uint64_t(count[i]);
        mesh.colors.emplace_back(uint8_t(c.x), uint8_t(c.y), uint8_t(c.z));
    }
}

} // namespace sg::synth
