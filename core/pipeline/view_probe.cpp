#include "pipeline/view_probe.h"

#include "render/box_geometry.h"
#include "view/point_projector.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace sg {

namespace {
// Probe renders are this many pixels wide: an object that covers a probe pixel covers ~100 of the final
// 1000 x 1000 image, far above the marker threshold, and a probe of a thinned scene is cheap enough for
// every pose of the search (bench/RESULTS.md: query_overhead; the prompt ceiling is the same as with
// larger probes).
constexpr int kProbeWidth = 96;
// Points kept for probing: enough to close every surface at probe resolution.
constexpr size_t kProbePoints = 15000;
// Samples of one object tested against the probe depth.
constexpr size_t kObjectSamples = 200;

float surface_area_estimate(const Box& b) {
    const glm::vec3 s = glm::max(b.size, glm::vec3(0.1f));
    // floor, a ceiling's worth of furniture tops, and the walls
    return 2.0f * s.x * s.y + 2.0f * (s.x + s.y) * s.z;
}

void thin_points(const std::vector<glm::vec3>& from, std::vector<glm::vec3>& to) {
    const size_t stride = std::max<size_t>(1, (from.size() + kProbePoints - 1) / kProbePoints);
    to.reserve(from.size() / stride + 1);
    for (size_t i = 0; i < from.size(); i += stride)
        to.push_back(from[i]);
}

// Area-weighted samples of a mesh without points: large triangles (walls, floors) need samples of their
// own, or the probe would look through them.
void sample_mesh(const Mesh& mesh, std::vector<glm::vec3>& out) {
    double area = 0.0;
    for (const auto& f : mesh.faces)
        area += 0.5 * glm::length(glm::cross(mesh.positions[f.y] - mesh.positions[f.x],
                                             mesh.positions[f.z] - mesh.positions[f.x]));
    const double per_m2 = area > 0.0 ? double(kProbePoints) / area : 0.0;
    double carry = 0.0;
    uint32_t state = 0x9e3779b9u; // fixed: a probe is deterministic
    auto uniform = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);
    };
    for (const auto& f : mesh.faces) {
        const glm::vec3 a = mesh.positions[f.x], b = mesh.positions[f.y], c = mesh.positions[f.z];
        carry += per_m2 * 0.5 * glm::length(glm::cross(b - a, c - a));
        for (; carry >= 1.0; carry -= 1.0) {
            float u = uniform(), v = uniform();
            if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
            out.push_back(a + u * (b - a) + v * (c - a));
        }
    }
}

Camera probe_camera(const Camera& full) {
    Camera cam = full;
    cam.width = kProbeWidth;
    cam.height = std::max(1, int(std::lround(float(kProbeWidth) * float(full.height) / float(full.width))));
    return cam;
}
} // namespace

Probe make_probe(const Scene& scene, const RenderOptions& final_render) {
    Probe p;
    p.scene_bounds = scene.bounds();
    p.render = final_render;
    p.render.texture = false;
    p.render.box_wireframe = false;
    const RenderMode mode = resolve_render_mode(scene, final_render.mode);
    if (mode == RenderMode::Boxes || scene.boxes_only()) {
        p.boxes = true;
        p.render.mode = RenderMode::Boxes;
        p.scene.objects = scene.objects;
        p.tolerance_m = 0.1f;
        return p;
    }
    auto& pts = p.scene.points.positions;
    if (!scene.points.empty())
        thin_points(scene.points.positions, pts);
    else if (scene.mesh)
        sample_mesh(*scene.mesh, pts);
    p.scene.points.colors.assign(pts.size(), Rgb8(128));
    p.render.mode = RenderMode::Points;
    // Splats wide enough that the thinned surfaces stay closed.
    const float spacing =
        std::sqrt(surface_area_estimate(p.scene_bounds) / float(std::max<size_t>(1, pts.size())));
    p.render.point_radius_m = std::clamp(0.9f * spacing, 0.01f, 0.2f);
    p.tolerance_m = std::max(0.1f, 2.0f * p.render.point_radius_m);
    // The thinned copy must be cut where the real render is cut.
    if (final_render.ceiling_cut) {
        p.render.ceiling_cut = true;
        const Box& b = p.scene_bounds;
        p.scene.points.positions.push_back(glm::vec3(b.center.x, b.center.y, b.max().z));
        p.scene.points.colors.push_back(Rgb8(128));
    }
    return p;
}

namespace {
// What identifies a scene's geometry for the per-thread caches: its address and enough of its contents
// that a scene freed and another read into the same memory does not pass for it.
struct GeometryKey {
    const Scene* scene = nullptr;
    size_t points = 0, vertices = 0, faces = 0;
    glm::vec3 first{0.0f}, last{0.0f};
    bool cut = false;
    float cut_m = 0.0f;
    bool operator==(const GeometryKey&) const = default;
};

GeometryKey geometry_key(const Scene& s, const RenderOptions& r) {
    GeometryKey k{&s, s.points.size(), s.mesh ? s.mesh->positions.size() : 0,
                  s.mesh ? s.mesh->faces.size() : 0};
    const auto& v = s.points.empty() && s.mesh ? s.mesh->positions : s.points.positions;
    if (!v.empty()) k.first = v.front(), k.last = v.back();
    k.cut = r.ceiling_cut, k.cut_m = r.ceiling_cut_m;
    return k;
}

// The value this thread made last for `key`, made anew when the key changes (each call site keeps its
// own: `make`'s type is its lambda's).
template <class Key, class Make> auto last_for_thread(const Key& key, Make make) {
    using T = decltype(make());
    thread_local std::optional<Key> cached_key;
    thread_local std::shared_ptr<const T> cached;
    if (!cached || !(*cached_key == key)) {
        cached = std::make_shared<const T>(make());
        cached_key = key;
    }
    return cached;
}
} // namespace

std::shared_ptr<const Probe> shared_probe(const Scene& scene, const RenderOptions& final_render) {
    // A layout's probe is a copy of the objects, which a caller may change between queries: made anew.
    if (resolve_render_mode(scene, final_render.mode) == RenderMode::Boxes || scene.boxes_only())
        return std::make_shared<const Probe>(make_probe(scene, final_render));
    return last_for_thread(std::pair{geometry_key(scene, final_render), final_render},
                           [&] { return make_probe(scene, final_render); });
}

std::shared_ptr<const FreeSpace> probe_free_space(const Scene& scene, const Probe& probe) {
    if (probe.boxes) return std::make_shared<const FreeSpace>(Scene{}, 0.0f);
    return last_for_thread(geometry_key(scene, probe.render), [&] {
        return FreeSpace(scene, ceiling_clip_z(scene, probe.render.ceiling_cut, probe.render.ceiling_cut_m));
    });
}

// What the depth test would see of one object: its points (as Fusion Alignment uses them) or its box.
ProbeTarget probe_target(const Scene& scene, const Object& o, bool candidate, bool boxes) {
    ProbeTarget t{o.id, candidate, {}};
    if (boxes || o.point_indices.empty() || scene.points.empty()) {
        t.samples = box_surface_samples(o.box, 8);
        return t;
    }
    const size_t stride = std::max<size_t>(1, o.point_indices.size() / kObjectSamples);
    for (size_t i = 0; i < o.point_indices.size(); i += stride)
        if (o.point_indices[i] < scene.points.size())
            t.samples.push_back(scene.points.positions[o.point_indices[i]]);
    return t;
}

ProbeLook probe_look(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& full,
                     Renderer& renderer) {
    const Camera cam = probe_camera(full);
    const RenderResult r = renderer.render(probe.scene, cam, probe.render);
    ProbeLook look;
    look.width = cam.width, look.height = cam.height;
    const size_t n = size_t(cam.width) * cam.height;
    look.empty.assign(n, true);
    size_t empty = n;
    if (r.depth.meters.size() == n)
        for (size_t i = 0; i < n; ++i)
            if (r.depth.meters[i] > 0.0f) look.empty[i] = false, --empty;
    look.background = float(empty) / float(std::max<size_t>(1, n));
    const PointProjector project(cam);
    look.seen.assign(targets.size(), 0);
    look.x0 = cam.width, look.y0 = cam.height;
    look.rects.assign(targets.size(), {cam.width, cam.height, 0, 0});
    look.seen_pixels.assign(targets.size(), {});
    std::vector<int> stamp(n, -1);
    for (size_t k = 0; k < targets.size(); ++k)
        for (const auto& p : targets[k].samples) {
            if (p.z > r.clip_z) continue;
            const glm::vec3 q = project(p);
            if (!(q.z > cam.near_plane) || !(q.x >= 0.0f) || !(q.y >= 0.0f) || q.x >= float(cam.width) ||
                q.y >= float(cam.height))
                continue;
            const size_t idx = size_t(int(q.y)) * cam.width + size_t(int(q.x));
            const float d = r.depth.meters.empty() ? 0.0f : r.depth.meters[idx];
            if (d > 0.0f && std::fabs(d - q.z) <= probe.tolerance_m && stamp[idx] != int(k)) {
                stamp[idx] = int(k);
                ++look.seen[k];
                look.seen_pixels[k].push_back(int(idx));
                ProbeLook::Rect& t = look.rects[k];
                t.x0 = std::min(t.x0, int(q.x)), t.x1 = std::max(t.x1, int(q.x) + 1);
                t.y0 = std::min(t.y0, int(q.y)), t.y1 = std::max(t.y1, int(q.y) + 1);
            }
        }
    for (const ProbeLook::Rect& t : look.rects)
        if (t.x0 < t.x1) {
            look.x0 = std::min(look.x0, t.x0), look.x1 = std::max(look.x1, t.x1);
            look.y0 = std::min(look.y0, t.y0), look.y1 = std::max(look.y1, t.y1);
        }
    return look;
}

bool inside_any_box(const Scene& scene, const glm::vec3& p, float margin) {
    return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const Object& o) {
        Box b = o.box;
        b.size += glm::vec3(2.0f * margin);
        return b.contains(p);
    });
}

} // namespace sg
