#pragma once
// The depth test of Fusion Alignment: which pixels of each object survive against the rendered depth.
#include "image/image.h"
#include "scene/scene.h"
#include "view/camera.h"

#include <vector>

namespace sg {

struct ObjectVisibility {
    int id = -1;
    int projected_pixels = 0; // distinct pixels its samples land on inside the image
    int visible_pixels = 0;   // of those, pixels where the sample agrees with the depth buffer
    glm::vec2 centre{0.0f};   // visible pixel nearest to the mean of the visible pixels
};

struct VisibilityOptions {
    float depth_tolerance_m = 0.1f;
    float clip_z = 1e30f;         // samples above the ceiling cut are not part of the image
    bool depth_test = true;       // false: the release's behaviour (every projected pixel counts)
    bool use_box_samples = false; // sample box surfaces even when the object has points (layout renders)
};

std::vector<ObjectVisibility> compute_visibility(const Scene& scene, const Camera& camera,
                                                 const DepthImage& depth, const std::vector<int>& ids,
                                                 const VisibilityOptions& options);

} // namespace sg
