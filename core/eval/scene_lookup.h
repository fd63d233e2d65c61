#pragma once
// A scene by path or by name: a path of any kind load_scene reads, the procedural room (the path
// "procedural"), and a scene named by a results row or a query found under a list of folders. The
// inspector, `figure` and `replay` open scenes this way.
#include "eval/query.h"
#include "scene/scene.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg {

inline constexpr const char* kProceduralPath = "procedural";

struct LoadedScene {
    std::shared_ptr<const Scene> scene;
    Box bounds;                        // scene->bounds(), which walks every point: panels read it every frame
    std::string path;                  // as given (what the recent list remembers)
    std::vector<LabeledQuery> queries; // queries.jsonl of a scene folder, with their truth
    std::string queries_error;         // why queries.jsonl could not be read, when it could not
};

// Throws sg::Error naming the path and the problem. `ranked`: the objects are a detector's, listed best
// first (score_by_listing_order), as with `--ranked-olt`.
LoadedScene load_scene_source(const std::string& path, bool ranked = false);

// A scene called scene_id: root/<id>, root/<id>.json, root/<id>.ply, or a root that is itself the
// scene, tried for each root in order. "procedural_room" is the procedural room.
std::optional<std::string> find_scene(const std::string& scene_id,
                                      const std::vector<std::filesystem::path>& roots);

} // namespace sg
