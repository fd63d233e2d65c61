#pragma once
// Where the inspector's scenes come from: a path of any kind load_scene reads, the procedural room
// (the path "procedural"), the default scene, and a scene named by a results row.
#include "eval/query.h"
#include "scene/scene.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg::ui {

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

// What seeground demo opens: the first scene of data/scenes/index.json, else the first scene folder
// (sorted by name) that has queries.jsonl, else the procedural room.
std::string default_scene_path(const std::filesystem::path& data_dir);

// A scene called scene_id: root/<id>, root/<id>.json, root/<id>.ply, or a root that is itself the
// scene, tried for each root in order. "procedural_room" is the procedural room.
std::optional<std::string> find_scene(const std::string& scene_id,
                                      const std::vector<std::filesystem::path>& roots);

// Most recent first, without duplicates, at most `limit` entries.
std::vector<std::string> push_recent(std::vector<std::string> recent, const std::string& path,
                                     size_t limit = 12);
std::vector<std::string> read_recent(const std::filesystem::path& file);
void write_recent(const std::filesystem::path& file, const std::vector<std::string>& recent);

} // namespace sg::ui
