#include "agent/viewer.h"

#include "agent/object_lookup.h"
#include "view/strategy.h"

#include <cmath>

namespace sg {

namespace {
glm::vec3 flat_unit(glm::vec3 v, const glm::vec3& fallback) {
    v.z = 0.0f;
    const float len = glm::length(v);
    return len > 1e-5f ? v / len : fallback;
}
} // namespace

ViewerFrame ViewerFrame::from_camera(const Camera& camera, std::string source) {
    ViewerFrame f;
    f.eye = camera.eye;
    f.forward = flat_unit(camera.target - camera.eye, {0.0f, 1.0f, 0.0f});
    f.right = glm::vec3(f.forward.y, -f.forward.x, 0.0f); // forward x up(+z)
    f.source = std::move(source);
    return f;
}

ViewerFrame ViewerFrame::standing_at(const glm::vec3& position, const glm::vec3& look_at,
                                     std::string source) {
    Camera c;
    c.eye = position;
    c.target = look_at;
    return from_camera(c, std::move(source));
}

ViewerFrame ViewerFrame::facing_anchor(const glm::vec3& anchor) const {
    // Closer than this to the anchor the direction to it means little.
    constexpr float kMinReach = 0.3f;
    if (!turns_at || glm::length(glm::vec2(anchor - *turns_at)) < kMinReach) return *this;
    return standing_at(*turns_at, anchor, {}); // only its axes are read
}

float ViewerFrame::bearing(const glm::vec3& p) const {
    const float z = depth(p);
    const float x = lateral(p);
    return std::atan2(x, std::max(z, 0.05f));
}

ViewerFrame viewer_for(const QueryStructure& q, const Scene& scene, const std::vector<std::string>& labels,
                       const std::vector<const Object*>& candidates, const Camera& engine_camera) {
    const auto objects_of = [&](const std::string& phrase) {
        if (phrase.empty()) return std::vector<const Object*>{};
        return same_class(phrase, q.target.phrase, labels) ? candidates
                                                           : objects_named(scene, labels, phrase);
    };
    const auto faced = objects_of(q.viewpoint.facing);
    const auto stood = objects_of(q.viewpoint.standing_at);
    const Box room = scene.bounds();
    if (!stood.empty()) {
        const glm::vec3 at = mean_centre(stood);
        const glm::vec3 look = faced.empty() ? room.center : mean_centre(faced);
        if (glm::length(glm::vec2(look - at)) > 0.3f)
            return ViewerFrame::standing_at(at, look,
                                            "standing at " + q.viewpoint.standing_at +
                                                (faced.empty() ? "" : ", facing " + q.viewpoint.facing));
    }
    if (!faced.empty()) {
        const Camera cam = query_aligned_camera(room, room.center, mean_centre(faced), ViewOptions{});
        return ViewerFrame::from_camera(cam, "facing " + q.viewpoint.facing);
    }
    ViewerFrame engine = ViewerFrame::from_camera(engine_camera, "engine camera");
    engine.turns_at = room.center;
    return engine;
}

} // namespace sg
