#pragma once
// A boxes-only stand-in for the engine's ground(), used by `seeground eval` and the tests until
// ground() lands on main: the same steps in the same order (labels, parse, label matching, anchors,
// pseudo-anchor, query-aligned camera, choose), without rendering. Delete it once ground() exists
// and call that with GroundingOptions{.render = false}.
#include "agent/agent.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sg {

struct HarnessTrace {
    ParsedQuery parse;
    std::vector<std::string> target_labels, anchor_labels;
    std::vector<int> candidate_ids, anchor_ids;
    bool pseudo_anchor = false;
    glm::vec3 anchor_point{0.0f};
    Camera camera;
    Choice choice;
    std::optional<int> predicted_id; // only when the choice names an object of the scene
    std::optional<Box> predicted_box;
    std::vector<Exchange> exchanges;
};

HarnessTrace ground_boxes_only(const Scene& scene, const QueryText& query, Agent& agent);

} // namespace sg
