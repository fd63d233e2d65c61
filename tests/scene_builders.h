#pragma once
// Small hand-built boxes-only scenes for agent tests: every object is a labelled axis-aligned box.
#include "scene/scene.h"

#include <string>

namespace sg::test {

inline Object box_object(int id, std::string label, glm::vec3 centre, glm::vec3 size) {
    Object o;
    o.id = id;
    o.label = std::move(label);
    o.box = Box{centre, size};
    return o;
}

// A 6 x 6 m room (x, y in [-3, 3]) outlined by four thin wall-side cabinets far from the action, so
// the scene's bounds and centre are known: centre (0, 0), floor at z = 0.
inline Scene room_scene() {
    Scene s;
    s.name = "test_room";
    s.objects.push_back(box_object(100, "radiator", {-2.95f, -2.95f, 0.5f}, {0.1f, 0.1f, 1.0f}));
    s.objects.push_back(box_object(101, "radiator", {2.95f, 2.95f, 1.25f}, {0.1f, 0.1f, 2.5f}));
    return s;
}

} // namespace sg::test
