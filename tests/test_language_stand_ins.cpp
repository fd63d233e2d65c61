// Stand-ins for references the object table lacks: "the lamp by the window" in a scene whose table
// has the window's curtain but no window.
#include "agent/offline_agent.h"
#include "ground_no_render.h"
#include "language/stand_ins.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::box_object;

TEST_CASE("stand-ins are offered for the object named, plural or not, and only for it",
          "[language][stand_ins]") {
    CHECK(stand_ins("window").front() == "curtain");
    CHECK(stand_ins("windows").front() == "curtain");
    CHECK(stand_ins("chalkboard").front() == "whiteboard");
    CHECK(stand_ins("chair").empty());
    CHECK(stand_ins("").empty());
}

TEST_CASE("a reference the scene lacks is found through its stand-in", "[agent][stand_ins]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "curtain", {-2.9f, 0.0f, 1.5f}, {0.1f, 1.5f, 2.0f}));
    s.objects.push_back(box_object(2, "lamp", {-2.5f, 0.3f, 0.5f}, {0.3f, 0.3f, 1.0f}));
    s.objects.push_back(box_object(3, "lamp", {2.5f, -1.0f, 0.5f}, {0.3f, 0.3f, 1.0f}));
    OfflineAgent agent;
    const auto t =
        sg::test::ground_no_render(s, QueryText{"q", s.name, "the lamp next to the window"}, agent);
    CHECK(t.predicted_id == 2);
}
