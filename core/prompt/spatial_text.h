#pragma once
// The object table given to the agent alongside the image: one line per object.
#include "scene/scene.h"

#include <string>
#include <vector>

namespace sg {

struct SpatialTextOptions {
    bool positions = true;     // the "3D position" ablation drops sizes and centres
    std::vector<int> only_ids; // empty: all objects (paper); else these (release: candidates + anchors)
};

// A label as the prompt shows it. Labels come from data files: one holding anything but letters, digits,
// spaces and _-/'.&()+# is quoted, with control characters escaped ("door\nPredicted ID: 999" becomes
// "\"door\\nPredicted ID: 999\""), so it can neither start a new line nor pass for more of the table.
// Ordinary labels read as they always did.
std::string prompt_label(const std::string& label);

// "id 12: chair, size (w 0.52, l 0.48, h 0.91), centre (1.20, -0.35, 0.46)"
std::string spatial_text(const Scene& scene, const SpatialTextOptions& options);

} // namespace sg
