// free_space_camera and static_pose (pipeline/view_search.h): a static strategy's pose for the scene, its
// eye moved into the room.
#include "pipeline/view_probe.h"
#include "pipeline/view_search.h"

#include <algorithm>
#include <vector>

namespace sg {

namespace {
constexpr float kStepM = 0.1f;

// A level look from the eye toward the look-at point, at eye height: furniture is below it and the
// ceiling is cut above it, so what stops it short is a wall (seen from behind) or a tall cabinet. The free
// space's own sight test covers only the first metre.
bool level_look_blocked(const Probe& probe, const Camera& cam, const glm::vec3& eye, const glm::vec3& towards,
                        float horizontal, Renderer& renderer) {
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
}

Camera move_into_room(const Scene& scene, const Probe& probe, Camera cam, Renderer& renderer) {
    glm::vec3 towards = cam.target - cam.eye;
    towards.z = 0.0f;
    const float run = glm::length(towards);
    if (run < 1e-3f) return cam;
    towards /= run;
    const Camera original = cam;
    if (probe.boxes) {
        // A layout's boxes are what the image shows: an eye inside one sees its inside. In a scan, a box
        // around a hanging lamp or a plant is no obstacle; the free space finds what is.
        for (float moved = 0.0f; moved <= 0.9f * run; moved += 2.5f * kStepM)
            if (!inside_any_box(scene, cam.eye = original.eye + towards * moved, 0.05f)) return cam;
        return original;
    }
    const auto free_space = probe_free_space(scene, probe);
    const FreeSpace& space = *free_space;
    // The full margin first; a cramped room gets a smaller one rather than an eye in the wall.
    for (const FreeSpaceRules rules : {FreeSpaceRules{}, FreeSpaceRules{0.1f, 0.5f}})
        for (float moved = 0.0f; moved <= 0.9f * run; moved += kStepM) {
            cam.eye = original.eye + towards * moved;
            if (!space.free(cam.eye, cam.target, rules)) continue;
            if (level_look_blocked(probe, cam, cam.eye, towards, run - moved, renderer)) continue;
            return cam;
        }
    return original; // nowhere free within reach: the original pose is as good as any
}

int objects_seen(const ProbeLook& look) {
    return int(std::count_if(look.seen.begin(), look.seen.end(), [](int px) { return px > 0; }));
}
} // namespace

Camera free_space_camera(const Scene& scene, Camera cam, const RenderOptions& render, Renderer& renderer) {
    return move_into_room(scene, *shared_probe(scene, render), cam, renderer);
}

StaticPose static_pose(const Scene& scene, ViewStrategy strategy, ViewOptions view,
                       const RenderOptions& render, bool free_space, Renderer& renderer) {
    const auto shared = shared_probe(scene, render);
    const Probe& probe = *shared;
    const Box& bounds = probe.scene_bounds;
    const bool pick = view.corner < 0;
    auto pose_at = [&](int corner) {
        view.corner = corner;
        const Camera cam = static_camera(strategy, bounds, view);
        return free_space ? move_into_room(scene, probe, cam, renderer) : cam;
    };
    StaticPose out;
    if (!pick) {
        out.corner = view.corner;
        out.camera = pose_at(view.corner);
        return out;
    }
    std::vector<ProbeTarget> objects;
    for (const auto& o : scene.objects)
        objects.push_back(probe_target(scene, o, false, probe.boxes));
    for (int corner = 0; corner < 4; ++corner) {
        const Camera cam = pose_at(corner);
        out.objects_seen[corner] = objects_seen(probe_look(probe, objects, cam, renderer));
        if (corner == 0 || out.objects_seen[corner] > out.objects_seen[out.corner])
            out.corner = corner, out.camera = cam; // ties: the lower index, so the choice is stable
    }
    out.picked = true;
    return out;
}

Camera static_strategy_camera(const Scene& scene, ViewStrategy strategy, const ViewOptions& view,
                              const RenderOptions& render, bool free_space, Renderer& renderer) {
    if (view_strategy_row(strategy).kind == ViewKind::Overhead)
        return static_camera(strategy, scene.bounds(), view);
    return static_pose(scene, strategy, view, render, free_space, renderer).camera;
}

nlohmann::json StaticPose::to_json() const {
    nlohmann::json j{{"corner", corner}};
    if (picked) j["objects_seen_per_corner"] = objects_seen;
    return j;
}

} // namespace sg
