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

TEST_CASE("a stand-in matches by its own name: a closet door is not any door", "[language][stand_ins]") {
    const auto door = labels_or_stand_in("closet", {"door", "closet wall"}, kMinLabelScore);
    REQUIRE(door.size() == 1);
    CHECK(door.front().label == "closet wall");
    CHECK(labels_or_stand_in("closet", {"door", "bed"}, kMinLabelScore).empty());
    // A label the phrase names comes first, at its own score.
    const auto bed = labels_or_stand_in("bed", {"bed", "pillow"}, kMinLabelScore);
    REQUIRE(!bed.empty());
    CHECK(bed.front().score == 1.0f);
}

TEST_CASE("a target the scene lacks is looked for under its stand-in", "[agent][stand_ins]") {
    Scene s = test::room_scene();
    // A detector called the blinds "window"; the one by the door is meant.
    s.objects.push_back(box_object(1, "window", {-2.9f, 0.0f, 1.5f}, {0.1f, 1.2f, 1.2f}));
    s.objects.push_back(box_object(2, "window", {2.9f, -2.0f, 1.5f}, {0.1f, 1.2f, 1.2f}));
    s.objects.push_back(box_object(3, "door", {2.5f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(4, "chair", {0.0f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    OfflineAgent agent;
    const auto t = sg::test::ground_no_render(
        s, QueryText{"q", s.name, "these blinds are brown . they are close to the door ."}, agent);
    CHECK(t.candidate_ids == std::vector<int>{1, 2});
    CHECK(t.predicted_id == 2);
}

TEST_CASE("curtains hang at a window: a table without curtains finds the box by the window",
          "[agent][stand_ins]") {
    const auto alternatives = stand_ins("curtains");
    REQUIRE(!alternatives.empty());
    CHECK(alternatives.front() == "blinds");
    const auto window = labels_or_stand_in("curtains", {"window", "box"}, kMinLabelScore);
    REQUIRE(window.size() == 1);
    CHECK(window.front().label == "window");
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "window", {-2.9f, 0.0f, 1.5f}, {0.1f, 1.2f, 1.2f}));
    s.objects.push_back(box_object(2, "box", {2.5f, 1.0f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    s.objects.push_back(box_object(3, "box", {-2.5f, 0.2f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    OfflineAgent agent;
    const auto t =
        sg::test::ground_no_render(s, QueryText{"q", s.name, "the box next to the curtains"}, agent);
    CHECK(t.predicted_id == 3);
}
