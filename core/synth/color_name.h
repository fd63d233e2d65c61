#pragma once
// Names for colours as people say them in referring expressions ("the red chair").
#include "synth/surface.h"

#include <string>

namespace sg::synth {

// One of: black, gray, white, brown, beige, red, orange, yellow, green, blue, purple, pink.
std::string color_name(const glm::vec3& rgb);

struct DominantColor {
    std::string name;
    float share = 0.0f; // fraction of the surface whose colour has that name
};
// The name covering the most surface, from a fixed number of area-weighted samples (so it does not
// depend on the output point density).
DominantColor dominant_color(const Instance& inst, uint64_t seed);

} // namespace sg::synth
