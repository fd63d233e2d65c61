#pragma once
// A summary of a loaded scene for `seeground info`: what it holds, where it came from, how big it is.
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sg {

// Human-readable, several lines: name, source, counts, bounds, labels by frequency, memory, then the
// loader's warnings.
std::string describe_scene(const Scene& scene);
// The same facts as JSON, for scripts.
nlohmann::json describe_scene_json(const Scene& scene);

} // namespace sg
