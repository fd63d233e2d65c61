#pragma once
// A detector often reports one object twice: two overlapping boxes of the same label, or a fragment
// inside the whole. Kept as rivals, the copies split every "leftmost", "third from the right" or
// "between two others" among objects that are not there.
#include "scene/scene.h"

#include <vector>

namespace sg {

// The candidates without one box of each same-label pair that overlaps by more than `iou` or whose
// smaller box lies more than `contained` inside the larger: the lower-scored one when both have a
// detector's score, else the smaller. Order is kept.
std::vector<const Object*> without_duplicate_detections(const std::vector<const Object*>& candidates,
                                                        float iou, float contained);

} // namespace sg
