#pragma once
// Where the inspector's scenes come from: core's scene lookup (eval/scene_lookup.h), the default scene
// and the recent list.
#include "eval/scene_lookup.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg::ui {

using sg::find_scene;
using sg::kProceduralPath;
using sg::load_scene_source;
using sg::LoadedScene;

// What seeground demo opens: the first scene of data/scenes/index.json, else the first scene folder
// (sorted by name) that has queries.jsonl, else the procedural room.
std::string default_scene_path(const std::filesystem::path& data_dir);

// Most recent first, without duplicates, at most `limit` entries.
std::vector<std::string> push_recent(std::vector<std::string> recent, const std::string& path,
                                     size_t limit = 12);
std::vector<std::string> read_recent(const std::filesystem::path& file);
void write_recent(const std::filesystem::path& file, const std::vector<std::string>& recent);

} // namespace sg::ui
