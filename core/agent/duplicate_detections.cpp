#include "agent/duplicate_detections.h"

#include <algorithm>

namespace sg {

namespace {
float share_inside_smaller(const Box& a, const Box& b) {
    const glm::vec3 d = glm::max(glm::min(a.max(), b.max()) - glm::max(a.min(), b.min()), glm::vec3(0.0f));
    const float smaller = std::min(a.volume(), b.volume());
    return smaller > 0.0f ? d.x * d.y * d.z / smaller : 0.0f;
}
} // namespace

std::vector<const Object*> without_duplicate_detections(const std::vector<const Object*>& candidates,
                                                        float iou_cut, float contained_cut) {
    if (iou_cut <= 0.0f && contained_cut <= 0.0f) return candidates;
    std::vector<bool> dropped(candidates.size(), false);
    for (size_t i = 0; i < candidates.size(); ++i)
        for (size_t j = i + 1; j < candidates.size(); ++j) {
            const Object& a = *candidates[i];
            const Object& b = *candidates[j];
            if (a.label != b.label) continue;
            const bool same = (iou_cut > 0.0f && iou(a.box, b.box) > iou_cut) ||
                              (contained_cut > 0.0f && share_inside_smaller(a.box, b.box) > contained_cut);
            if (!same) continue;
            // The detector's own ranking says which copy it meant; without one, the fuller box.
            const bool drop_a = a.score && b.score ? *a.score < *b.score : a.box.volume() < b.box.volume();
            dropped[drop_a ? i : j] = true;
        }
    std::vector<const Object*> out;
    for (size_t i = 0; i < candidates.size(); ++i)
        if (!dropped[i]) out.push_back(candidates[i]);
    return out;
}

} // namespace sg
