#pragma once
// The 3D view's cutaway: the room's walls on the camera's side are left out, so a low orbit looks into
// the room instead of at the back of a wall (the ceiling cut does the same from above). A wall is the
// geometry within a band of one of the room's four vertical sides; what lies inside an object's box
// (a wardrobe against that wall) and the floor stay.
#include "scene/scene.h"

#include <cstdint>

namespace sg {

// Bits of the sides the eye is beyond: 1 = -x, 2 = +x, 4 = -y, 8 = +y. 0 when the eye is above the
// room's footprint, or inside it.
[[nodiscard]] uint8_t sides_facing(const Box& room, glm::vec3 eye);

// A copy of the scene without its points and mesh faces near the given sides (objects unchanged).
[[nodiscard]] Scene cut_walls(const Scene& scene, const Box& room, uint8_t sides, float band_m = 0.25f);

} // namespace sg
