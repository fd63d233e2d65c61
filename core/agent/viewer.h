#pragma once
// Where the speaker stands. View-dependent words ("left", "behind") are judged in this frame: by
// default the query-aligned camera the engine rendered from (the paper's viewpoint: from the room
// centre towards the anchor); "with your back to the door" moves the viewer to the door instead. "In
// front of" / "behind" an object against a wall are its room side instead (binary_scores.cpp). With no
// viewpoint, "left of the door" turns from the room centre to face each door in turn (facing_anchor).
#include "language/query_structure.h"
#include "scene/scene.h"
#include "view/camera.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace sg {

struct ViewerFrame {
    glm::vec3 eye{0.0f};
    glm::vec3 right{1.0f, 0.0f, 0.0f};   // horizontal
    glm::vec3 forward{0.0f, 1.0f, 0.0f}; // horizontal
    std::string source;                  // "engine camera", "standing at door", ...
    // No viewpoint was named: the speaker stands here (the room's centre) and turns to face whichever
    // anchor a side word is measured from. One engine pose faces the anchors' centroid, which for two
    // doors on different walls is neither: on the dev split, the truth is on the named side of its
    // nearest anchor more often in the turned frame (ScanRefer gt boxes, at a wall: 88 % against 80 %).
    std::optional<glm::vec3> turns_at;

    static ViewerFrame from_camera(const Camera& camera, std::string source);
    // Viewer at `position`, looking horizontally towards `look_at`.
    static ViewerFrame standing_at(const glm::vec3& position, const glm::vec3& look_at, std::string source);

    // Signed sideways offset (metres, + to the right) and depth (metres along the view) of a point.
    [[nodiscard]] float lateral(const glm::vec3& p) const { return glm::dot(p - eye, right); }
    [[nodiscard]] float depth(const glm::vec3& p) const { return glm::dot(p - eye, forward); }
    // Bearing in radians, + to the right: what "further left in the picture" means.
    [[nodiscard]] float bearing(const glm::vec3& p) const;
    // The frame "left of" / "right of" `anchor` is judged in: turned to face it when `turns_at` is set
    // and the anchor is not underfoot, else this frame.
    [[nodiscard]] ViewerFrame facing_anchor(const glm::vec3& anchor) const;
};

// The frame the query's view words are judged in. No viewpoint: the engine's camera, turning at the
// room centre to face the anchor of a side word. Facing X: the query-aligned camera towards X (what
// the engine renders when X is the anchor). Standing at Y: at Y, facing X when one is named, else the
// room centre. A viewpoint of the target's own class ("facing the couches, the one on the left") faces
// the candidates' centroid.
ViewerFrame viewer_for(const QueryStructure& query, const Scene& scene,
                       const std::vector<std::string>& labels, const std::vector<const Object*>& candidates,
                       const Camera& engine_camera);

} // namespace sg
