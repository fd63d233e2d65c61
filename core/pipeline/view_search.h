#pragma once
// The framed query view: the paper's idea (look toward the anchor from inside the room) with the pose
// chosen so that the candidates and an anchor are inside the frustum and pass the depth test. A small set
// of poses around the paper's one (other azimuths, heights, back-off distances, a wider field of view) is
// scored on a cheap low-resolution render of a thinned copy of the scene, by the candidate and anchor
// pixels that survive the depth test; the best one (or the best N that together show the most) is kept.
// The same probe keeps the static strategies' eye out of walls.
#include "render/renderer.h"
#include "scene/scene.h"
#include "view/strategy.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sg {

struct ViewSearchInput {
    const Scene& scene;
    std::vector<int> candidate_ids;
    std::vector<int> anchor_ids; // every anchor object; the search aims at the one nearest the candidates
    ViewOptions view;            // size, fov, heights of the paper's pose
    RenderOptions render;        // the final render's (ceiling cut, mode)
};

struct ScoredPose {
    std::string name; // "paper", "az+30 low", ...
    Camera camera;
    double score = 0.0;
    int candidates_seen = 0;
    int candidates = 0;
    bool anchor_seen = false;
    std::vector<int> seen_ids; // candidates and anchors with visible probe pixels
};

struct ViewSearchResult {
    std::vector<ScoredPose> chosen; // best first; several when asked for several views
    std::vector<ScoredPose> tried;  // every pose scored, in generation order (for the trace)
    double ms = 0.0;
    [[nodiscard]] nlohmann::json to_json() const;
};

// Several anchors of one label: the instance nearest the candidates stands for the label (aiming at the
// midpoint of five doors looks at none of them). Returns the ids kept, in input order.
std::vector<int> nearest_anchor_per_label(const Scene& scene, const std::vector<int>& candidate_ids,
                                          const std::vector<int>& anchor_ids);

ViewSearchResult search_query_views(const ViewSearchInput& input, int views, Renderer& renderer);

// A static strategy's camera with its eye moved toward the look-at point until the line of sight is not
// blocked near the eye (a bounding-box corner of an L-shaped room is outside the room) and the eye is not
// inside an object's box. Boxes-only scenes only get the box check.
Camera free_space_camera(const Scene& scene, Camera camera, const RenderOptions& render, Renderer& renderer);

} // namespace sg
