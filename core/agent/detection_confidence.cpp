#include "agent/detection_confidence.h"

namespace sg {

std::vector<float> detection_prior(const std::vector<const Object*>& candidates, float weight) {
    std::vector<float> out;
    out.reserve(candidates.size());
    for (const Object* c : candidates)
        out.push_back(-weight * doubt(*c));
    return out;
}

} // namespace sg
