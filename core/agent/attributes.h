#pragma once
// Attribute evidence: colour from the object's own points (unknown for a boxes-only scene, where it
// counts for nothing) and footprint shape ("round" tables are about as wide as long, "rectangular"
// ones are not).
#include "language/query_structure.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace sg {

// Name of the dominant colour family of an object's points ("white", "brown", ...); empty when the
// object has no points.
std::string object_color_name(const Scene& scene, const Object& object);

// Colour names that count as the same family ("grey" ~ "gray" ~ "silver").
bool colors_agree(const std::string& said, const std::string& seen);

struct AttributeEvidence {
    std::vector<float> scores; // per candidate, added to the total
    std::vector<std::string> seen_colors;
    bool colors_known = false;
};

AttributeEvidence score_attributes(const Scene& scene, const std::vector<const Object*>& candidates,
                                   const TargetPhrase& target);

} // namespace sg
