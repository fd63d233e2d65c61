#include "pipeline/view_search.h"

#include "render/box_geometry.h"
#include "view/point_projector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <set>

namespace sg {

namespace {
// Probe renders are this many pixels wide: an object that covers a probe pixel covers ~100 of the final
// 1000 x 1000 image, far above the marker threshold, and a probe of a thinned scene costs about half a
// millisecond (all 17 poses: 8.5 ms against 14.3 at 128 px and 30k points, with the same ceiling on the
// shipped scenes, Nr3D, ScanRefer and scene0000_00).
constexpr int kProbeWidth = 96;
// Points kept for probing: enough to close every surface at probe resolution.
constexpr size_t kProbePoints = 15000;
// Samples of one object tested against the probe depth.
constexpr size_t kObjectSamples = 200;

using Clock = std::chrono::steady_clock;

struct Probe {
    Scene scene; // thinned points, or the boxes themselves for layout renders
    RenderOptions render;
    bool boxes = false;
    float tolerance_m = 0.15f;
};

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

Probe make_probe(const Scene& scene, const RenderOptions& final_render) {
    Probe p;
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
        std::sqrt(surface_area_estimate(scene.bounds()) / float(std::max<size_t>(1, pts.size())));
    p.render.point_radius_m = std::clamp(0.9f * spacing, 0.01f, 0.2f);
    p.tolerance_m = std::max(0.1f, 2.0f * p.render.point_radius_m);
    // The thinned copy must be cut where the real render is cut.
    if (final_render.ceiling_cut) {
        p.render.ceiling_cut = true;
        p.scene.points.positions.push_back(
            glm::vec3(scene.bounds().center.x, scene.bounds().center.y, scene.bounds().max().z));
        p.scene.points.colors.push_back(Rgb8(128));
    }
    return p;
}

// What the depth test would see of one object: its points (as Fusion Alignment uses them) or its box.
std::vector<glm::vec3> object_samples(const Scene& scene, const Object& o, bool boxes) {
    std::vector<glm::vec3> s;
    if (boxes || o.point_indices.empty() || scene.points.empty()) return box_surface_samples(o.box, 8);
    const size_t stride = std::max<size_t>(1, o.point_indices.size() / kObjectSamples);
    for (size_t i = 0; i < o.point_indices.size(); i += stride)
        if (o.point_indices[i] < scene.points.size()) s.push_back(scene.points.positions[o.point_indices[i]]);
    return s;
}

struct Target {
    int id;
    bool candidate;
    std::vector<glm::vec3> samples;
};

// Visible probe pixels of each target from one camera.
std::vector<int> probe_visible(const Probe& probe, const std::vector<Target>& targets, const Camera& full,
                               Renderer& renderer) {
    Camera cam = full;
    cam.width = kProbeWidth;
    cam.height = std::max(1, int(std::lround(float(kProbeWidth) * float(full.height) / float(full.width))));
    const RenderResult r = renderer.render(probe.scene, cam, probe.render);
    const PointProjector project(cam);
    std::vector<int> seen(targets.size(), 0);
    std::vector<int> stamp(size_t(cam.width) * cam.height, -1);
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
                ++seen[k];
            }
        }
    return seen;
}

glm::vec3 direction(float azimuth, float pitch) {
    return {std::cos(pitch) * std::cos(azimuth), std::cos(pitch) * std::sin(azimuth), -std::sin(pitch)};
}

Camera look_at(const glm::vec3& eye, const glm::vec3& target, float fov, const ViewOptions& o,
               const Box& bounds) {
    Camera c;
    c.eye = eye;
    c.target = target;
    c.fov_y_deg = fov;
    c.width = o.width;
    c.height = o.height;
    const glm::vec3 f = glm::normalize(target - eye);
    c.up = std::abs(f.z) > 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    c.far_plane = 4.0f * glm::length(bounds.size) + 10.0f;
    return c;
}

// Distance back from `centre` along -forward at which every point fits in the frustum with a margin.
float fit_distance(const std::vector<glm::vec3>& points, const glm::vec3& centre, const glm::vec3& forward,
                   float fov_deg, float aspect) {
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 0.0f, 1.0f)));
    const glm::vec3 up = glm::cross(right, forward);
    const float ty = std::tan(glm::radians(fov_deg) * 0.5f) * 0.85f, tx = ty * aspect;
    float d = 1.0f;
    for (const auto& p : points) {
        const glm::vec3 r = p - centre;
        const float along = glm::dot(r, forward);
        d = std::max(
            {d, std::fabs(glm::dot(r, right)) / tx - along, std::fabs(glm::dot(r, up)) / ty - along});
    }
    return d;
}

bool inside_any_box(const Scene& scene, const glm::vec3& p, float margin) {
    return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const Object& o) {
        Box b = o.box;
        b.size += glm::vec3(2.0f * margin);
        return b.contains(p);
    });
}

// Shortens eye = centre - forward * d so the eye stays inside the room's footprint (geometry scenes:
// outside it the walls face the camera from behind).
float clamp_to_footprint(const Box& room, const glm::vec3& centre, const glm::vec3& forward, float d) {
    const glm::vec3 lo = room.min() + glm::vec3(0.15f), hi = room.max() - glm::vec3(0.15f);
    for (int axis = 0; axis < 2; ++axis) {
        const float step = -forward[axis];
        if (std::fabs(step) < 1e-5f) continue;
        const float limit = step > 0 ? hi[axis] : lo[axis];
        const float t = (limit - centre[axis]) / step;
        if (t >= 0.0f) d = std::min(d, t);
    }
    return std::max(d, 0.3f);
}

const Object* find_object(const Scene& s, int id) {
    return s.find(id);
}
} // namespace

nlohmann::json ViewSearchResult::to_json() const {
    auto pose = [](const ScoredPose& p) {
        return nlohmann::json{{"name", p.name},
                              {"score", p.score},
                              {"candidates_seen", p.candidates_seen},
                              {"candidates", p.candidates},
                              {"anchor_seen", p.anchor_seen},
                              {"eye", {p.camera.eye.x, p.camera.eye.y, p.camera.eye.z}},
                              {"target", {p.camera.target.x, p.camera.target.y, p.camera.target.z}},
                              {"fov_y_deg", p.camera.fov_y_deg}};
    };
    nlohmann::json j = {{"ms", ms}, {"chosen", nlohmann::json::array()}, {"tried", nlohmann::json::array()}};
    for (const auto& p : chosen)
        j["chosen"].push_back(pose(p));
    for (const auto& p : tried)
        j["tried"].push_back(pose(p));
    return j;
}

std::vector<int> nearest_anchor_per_label(const Scene& scene, const std::vector<int>& candidate_ids,
                                          const std::vector<int>& anchor_ids) {
    glm::vec3 centre(0.0f);
    int n = 0;
    for (int id : candidate_ids)
        if (const Object* o = find_object(scene, id)) centre += o->box.center, ++n;
    if (n == 0) return anchor_ids;
    centre /= float(n);
    std::vector<std::pair<std::string, int>> best; // label -> id
    for (int id : anchor_ids) {
        const Object* o = find_object(scene, id);
        if (!o) continue;
        auto it = std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first == o->label; });
        if (it == best.end()) {
            best.push_back({o->label, id});
        } else if (glm::length(o->box.center - centre) <
                   glm::length(find_object(scene, it->second)->box.center - centre)) {
            it->second = id;
        }
    }
    std::vector<int> kept;
    for (int id : anchor_ids)
        if (std::any_of(best.begin(), best.end(), [&](const auto& b) { return b.second == id; }))
            kept.push_back(id);
    return kept;
}

ViewSearchResult search_query_views(const ViewSearchInput& in, int views, Renderer& renderer) {
    const auto t0 = Clock::now();
    ViewSearchResult result;
    const Scene& scene = in.scene;
    const Box bounds = scene.bounds();
    const Probe probe = make_probe(scene, in.render);

    const std::vector<int> aimed = nearest_anchor_per_label(scene, in.candidate_ids, in.anchor_ids);
    std::vector<Target> targets;
    std::set<int> added;
    for (int id : in.candidate_ids)
        if (const Object* o = find_object(scene, id); o && added.insert(id).second)
            targets.push_back({id, true, object_samples(scene, *o, probe.boxes)});
    for (int id : in.anchor_ids)
        if (const Object* o = find_object(scene, id); o && added.insert(id).second)
            targets.push_back({id, false, object_samples(scene, *o, probe.boxes)});

    // What must be framed: the candidates and the aimed anchors.
    std::vector<glm::vec3> corners;
    Box focus{};
    bool have_focus = false;
    auto frame = [&](int id) {
        const Object* o = find_object(scene, id);
        if (!o) return;
        focus = have_focus ? focus.united(o->box) : o->box;
        have_focus = true;
        const glm::vec3 lo = o->box.min(), hi = o->box.max();
        for (int i = 0; i < 8; ++i)
            corners.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    };
    for (int id : in.candidate_ids)
        frame(id);
    for (int id : aimed)
        frame(id);
    if (!have_focus) focus = bounds;
    glm::vec3 centre = focus.center;
    centre.z = std::clamp(centre.z, bounds.min().z + 0.2f, bounds.min().z + 1.5f);

    // The paper's pose (aimed at the nearest anchor of each label) and its viewing direction.
    glm::vec3 aim(0.0f);
    for (int id : aimed)
        aim += find_object(scene, id)->box.center;
    aim = aimed.empty() ? centre : aim / float(aimed.size());
    ViewOptions paper_options = in.view;
    paper_options.placement = Placement::Paper;
    const Camera paper = query_aligned_camera(bounds, bounds.center, aim, paper_options);
    glm::vec3 dir0 = paper.target - paper.eye;
    dir0.z = 0.0f;
    const float az0 = glm::length(dir0) > 1e-4f ? std::atan2(dir0.y, dir0.x) : std::numbers::pi_v<float> / 2;

    struct Pose {
        std::string name;
        Camera camera;
        float penalty;
    };
    std::vector<Pose> poses{{"paper", paper, -0.15f}};
    const float aspect = float(in.view.width) / float(std::max(1, in.view.height));
    const bool geometry = !probe.boxes;
    for (int deg : {0, -35, 35, -70, 70, -110, 110, 180})
        for (float pitch_deg : {30.0f, 55.0f}) {
            const float az = az0 + glm::radians(float(deg));
            const glm::vec3 f = direction(az, glm::radians(pitch_deg));
            float fov = in.view.fov_y_deg;
            const float want = fit_distance(corners, centre, f, fov, aspect);
            float d = geometry ? clamp_to_footprint(bounds, centre, f, want) : want;
            if (d < want * 0.8f) { // the room is too small to step back: look wider instead
                fov = std::min(120.0f, fov + 25.0f);
                d = std::min(fit_distance(corners, centre, f, fov, aspect), d);
            }
            glm::vec3 eye = centre - f * d;
            // Never inside a box: step toward the centre until out of it.
            for (int k = 0; k < 6 && inside_any_box(scene, eye, 0.05f); ++k)
                eye = centre - f * (d *= 0.8f);
            if (inside_any_box(scene, eye, 0.05f)) continue;
            const float penalty = 0.6f * std::fabs(float(deg)) / 180.0f +
                                  (fov > in.view.fov_y_deg ? 0.1f : 0.0f) +
                                  (pitch_deg > 40.0f ? 0.05f : 0.0f);
            poses.push_back({"az" + std::string(deg >= 0 ? "+" : "") + std::to_string(deg) +
                                 (pitch_deg > 40.0f ? " high" : " low"),
                             look_at(eye, centre, fov, in.view, bounds), penalty});
        }

    const int n_candidates = int(in.candidate_ids.size());
    for (const auto& pose : poses) {
        const std::vector<int> px = probe_visible(probe, targets, pose.camera, renderer);
        ScoredPose s;
        s.name = pose.name;
        s.camera = pose.camera;
        s.candidates = n_candidates;
        double size_term = 0.0;
        for (size_t k = 0; k < targets.size(); ++k) {
            if (px[k] > 0) s.seen_ids.push_back(targets[k].id);
            if (targets[k].candidate) {
                s.candidates_seen += px[k] > 0;
                size_term += std::min(1.0, px[k] / 12.0);
            } else if (px[k] > 0) {
                s.anchor_seen = true;
            }
        }
        const bool has_anchor = !in.anchor_ids.empty();
        s.score = 4.0 * (n_candidates ? double(s.candidates_seen) / n_candidates : 1.0) +
                  (has_anchor ? 2.0 * s.anchor_seen : 0.0) + (n_candidates ? size_term / n_candidates : 0.0) -
                  pose.penalty;
        result.tried.push_back(s);
        // The paper's pose already shows every candidate well, and an anchor: nothing to search for (the
        // common case, so most queries pay one probe). Several views still look for a second one.
        const bool shows_all = s.candidates_seen == n_candidates && (!has_anchor || s.anchor_seen) &&
                               (n_candidates == 0 || size_term / n_candidates >= 0.75);
        if (pose.name == "paper" && shows_all && views <= 1) break;
    }

    // Best pose first, then greedily the poses that show the most of what is still unseen.
    std::vector<bool> used(result.tried.size(), false);
    std::set<int> covered;
    for (int v = 0; v < std::max(1, views) && v < int(result.tried.size()); ++v) {
        int best = -1;
        double best_value = -1e9;
        for (size_t i = 0; i < result.tried.size(); ++i) {
            if (used[i]) continue;
            const auto& p = result.tried[i];
            double value = p.score;
            if (v > 0) {
                int fresh = 0;
                for (int id : p.seen_ids)
                    fresh += !covered.count(id);
                // A second view must differ: a near twin of a chosen pose adds nothing for the reader.
                bool twin = false;
                for (const auto& c : result.chosen)
                    twin = twin || glm::dot(glm::normalize(c.camera.target - c.camera.eye),
                                            glm::normalize(p.camera.target - p.camera.eye)) > 0.85f;
                value = 10.0 * fresh + p.score - (twin ? 20.0 : 0.0);
            }
            if (value > best_value) best_value = value, best = int(i);
        }
        if (best < 0) break;
        used[size_t(best)] = true;
        for (int id : result.tried[size_t(best)].seen_ids)
            covered.insert(id);
        result.chosen.push_back(result.tried[size_t(best)]);
    }
    result.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return result;
}

Camera free_space_camera(const Scene& scene, Camera cam, const RenderOptions& render, Renderer& renderer) {
    glm::vec3 towards = cam.target - cam.eye;
    towards.z = 0.0f;
    const float run = glm::length(towards);
    if (run < 1e-3f) return cam;
    towards /= run;
    const Camera original = cam;
    const Probe probe = make_probe(scene, render);
    // A level look from the eye toward the look-at point, at eye height: furniture is below it and the
    // ceiling is cut above it, so what stops it short is a wall (seen from behind) or a tall cabinet.
    auto blocked = [&](const glm::vec3& eye, float horizontal) {
        Camera level;
        level.eye = eye;
        level.target = eye + towards;
        level.up = {0.0f, 0.0f, 1.0f};
        level.fov_y_deg = 20.0f;
        level.width = level.height = 32;
        level.far_plane = cam.far_plane;
        const RenderResult r = renderer.render(probe.scene, level, probe.render);
        std::vector<float> centre;
        for (int y = 12; y < 20; ++y)
            for (int x = 12; x < 20; ++x) {
                const float d = r.depth.meters[size_t(y) * 32 + x];
                centre.push_back(d > 0.0f ? d : 1e9f); // nothing there: free
            }
        std::nth_element(centre.begin(), centre.begin() + centre.size() / 2, centre.end());
        return centre[centre.size() / 2] < 0.85f * horizontal;
    };
    const float step = 0.25f;
    for (float moved = 0.0f; moved <= 0.9f * run; moved += step) {
        cam.eye = original.eye + towards * moved;
        // A layout's boxes are what the image shows: an eye inside one sees its inside. In a scan, a box
        // around a hanging lamp or a plant is no obstacle; the level look finds what is.
        if (probe.boxes) {
            if (inside_any_box(scene, cam.eye, 0.05f)) continue;
            return cam;
        }
        if (blocked(cam.eye, run - moved)) continue;
        if (moved == 0.0f) return original; // free where it stands
        // Just past a wall: a step more, so the wall's edge does not frame the view.
        const glm::vec3 clear = cam.eye + towards * (2.0f * step);
        if (moved + 2.0f * step < 0.9f * run && !blocked(clear, run - moved - 2.0f * step)) cam.eye = clear;
        return cam;
    }
    return original; // nowhere free within reach: the original pose is as good as any
}

} // namespace sg
