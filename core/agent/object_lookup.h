#pragma once
// Finding the objects a phrase names in a scene, for relation anchors: only the best-matching labels
// count, so "the door" is the doors and not also the door frames.
#include "scene/scene.h"

#include <string>
#include <vector>

namespace sg {

std::vector<std::string> scene_labels(const Scene& scene); // distinct, in first-seen order

// Do two phrases name the same kind of object here ("couches" / "sofa")? Compares their best labels.
bool same_class(const std::string& a, const std::string& b, const std::vector<std::string>& labels);

glm::vec3 mean_centre(const std::vector<const Object*>& objects);

// Objects whose label is among the best matches of `phrase` (within a small margin of the best score).
std::vector<const Object*> objects_named(const Scene& scene, const std::vector<std::string>& labels,
                                         const std::string& phrase, float margin = 0.12f);

} // namespace sg
