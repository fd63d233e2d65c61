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

// "id 12: chair, size (w 0.52, l 0.48, h 0.91), centre (1.20, -0.35, 0.46)"
std::string spatial_text(const Scene& scene, const SpatialTextOptions& options);

} // namespace sg
