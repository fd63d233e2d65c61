#pragma once
// A detector's boxes include fragments: a piece of a chair or a shelf, labelled like the whole. A box
// far smaller than the other objects of its label in the same scene is more likely such a piece than
// the object a description names, so it starts a little behind. Ground-truth boxes are rarely that
// much smaller than their classmates, so the prior costs little there.
#include "scene/scene.h"

#include <vector>

namespace sg {

// Per candidate, a score <= 0 to add to its total: 0 for boxes at least `ratio` of the median volume
// of their label here, falling by `weight` per factor e below that (capped at a factor of 20).
std::vector<float> fragment_prior(const Scene& scene, const std::vector<const Object*>& candidates,
                                  float weight, float ratio);

} // namespace sg
