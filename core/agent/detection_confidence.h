#pragma once
// Predicted boxes come with a detector's confidence, or the order it listed them in. About half of the
// boxes a detector ranks last are not real objects, against one in nine of those it ranks first
// (measured on SeeGround's Mask3D tables). So a box the detector doubted starts a little behind and
// counts a little less as a reference; one it hardly believed in takes no part in picks such as "the
// leftmost" (ScoringParams). Annotated boxes have no score and are never doubted.
#include "scene/scene.h"

#include <algorithm>
#include <vector>

namespace sg {

// 1 - score, in [0, 1]; 0 for a box without a score.
inline float doubt(const Object& o) {
    return o.score ? 1.0f - std::clamp(*o.score, 0.0f, 1.0f) : 0.0f;
}

// Per candidate, -weight x doubt, to add to its total.
std::vector<float> detection_prior(const std::vector<const Object*>& candidates, float weight);

} // namespace sg
