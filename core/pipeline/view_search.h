#pragma once
// The framed query view: the paper's idea (look toward the anchor from inside the room) with the pose
// chosen so that the candidates and an anchor are inside the frustum and pass the depth test. A small set
// of poses around the paper's one (other azimuths, heights, back-off distances, a wider field of view) is
// scored on a cheap low-resolution render of a thinned copy of the scene (view_probe.h), by the candidate
// and anchor pixels that survive the depth test. Two families: inside the room (the eye below the cut
// ceiling, the default) and high oblique poses above it, used only when no inside pose shows every
// candidate and an anchor. Every eye stands in the room's free space (view/free_space.h); the chosen view
// is re-aimed so that little of it is empty background (view_trim.h). The same free space keeps the
// static strategies' eye out of walls.
#include "render/renderer.h"
#include "scene/scene.h"
#include "view/strategy.h"

#include <nlohmann/json.hpp>

#include <array>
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

// Inside: the eye below the cut ceiling (in a room with no cut, below its top). Above: a high oblique
// look over the walls.
enum class ViewFamily { Inside, Above };
std::string to_string(ViewFamily family); // "inside" | "above"

struct ScoredPose {
    std::string name; // "paper", "inside az+35 low", "above az-70 high", ...
    ViewFamily family = ViewFamily::Inside;
    Camera camera;
    float background = 0.0f; // share of the probe image with nothing drawn (after re-aiming, when chosen)
    float background_in_targets = 0.0f; // when chosen: TrimResult's, the least any crop keeping them holds
    double score = 0.0;
    int candidates_seen = 0;
    int candidates = 0;
    bool anchor_seen = false;
    double size_share = 0.0;   // candidates' probe pixels, each saturating, over the candidates
    std::vector<int> seen_ids; // candidates and anchors with visible probe pixels
};

struct ViewSearchResult {
    std::vector<ScoredPose> chosen; // best first; several when asked for several views
    std::vector<ScoredPose> tried;  // every pose scored, in generation order (for the trace)
    // The first view's family; Above means no inside pose showed every candidate and an anchor.
    ViewFamily family = ViewFamily::Inside;
    double ms = 0.0;
    [[nodiscard]] nlohmann::json to_json() const;
};

// Several anchors of one label: the instance nearest the candidates stands for the label (aiming at the
// midpoint of five doors looks at none of them). Returns the ids kept, in input order.
std::vector<int> nearest_anchor_per_label(const Scene& scene, const std::vector<int>& candidate_ids,
                                          const std::vector<int>& anchor_ids);

ViewSearchResult search_query_views(const ViewSearchInput& input, int views, Renderer& renderer);

// A static strategy's camera with its eye moved toward the look-at point until it stands in the room's
// free space (FreeSpaceRules: 0.3 m from every surface, a floor below, the first metre of its sight open;
// a bounding-box corner of an L-shaped room or an edge just behind a scan's wall is not) and its level
// look toward the look-at point is not blocked. Boxes-only scenes only get the box check.
Camera free_space_camera(const Scene& scene, Camera camera, const RenderOptions& render, Renderer& renderer);

// A static strategy's pose: at its --corner, or with corner -1 (the default) at the one of its four
// corners / edges whose view shows the most of the scene's objects. That is one fixed view per scene
// (the query plays no part), not whichever corner the bounding box lists first: from the edge of a
// wall that holds half the room's furniture, the furniture is behind the eye. `free_space` moves each
// eye into the room (free_space_camera) before it is judged.
struct StaticPose {
    Camera camera;
    int corner = 0;
    bool picked = false;                         // chosen by objects_seen, not given
    std::array<int, 4> objects_seen{0, 0, 0, 0}; // objects with a visible probe pixel, per corner
    [[nodiscard]] nlohmann::json to_json() const;
};
StaticPose static_pose(const Scene& scene, ViewStrategy strategy, ViewOptions view,
                       const RenderOptions& render, bool free_space, Renderer& renderer);
// The camera of any static strategy as grounding uses it: the bird's-eye view, or static_pose's.
Camera static_strategy_camera(const Scene& scene, ViewStrategy strategy, const ViewOptions& view,
                              const RenderOptions& render, bool free_space, Renderer& renderer);

} // namespace sg
