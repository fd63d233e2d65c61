// The offline agent on hand-built scenes whose answer is known.
#include "agent/offline_agent.h"
#include "agent/relation_scores.h"
#include "agent/viewer.h"
#include "ground_no_render.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::box_object;

namespace {
std::optional<int> ask(const Scene& scene, const std::string& utterance) {
    OfflineAgent agent;
    const GroundingTrace t = sg::test::ground_no_render(scene, QueryText{"q", scene.name, utterance}, agent);
    return t.predicted_id;
}

// Two lamps either side of a bed on the +y wall: facing the bed from the room centre, x < 0 is left.
Scene bedroom() {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "bed", {0.0f, 2.0f, 0.3f}, {1.6f, 2.0f, 0.6f}));
    s.objects.push_back(box_object(2, "lamp", {-1.3f, 2.7f, 0.3f}, {0.4f, 0.4f, 0.6f}));
    s.objects.push_back(box_object(3, "lamp", {1.3f, 2.7f, 0.3f}, {0.4f, 0.4f, 0.6f}));
    s.objects.push_back(box_object(4, "door", {0.0f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    return s;
}
} // namespace

TEST_CASE("left and right are judged from the query-aligned viewer", "[agent][relations]") {
    const Scene s = bedroom();
    CHECK(ask(s, "facing the bed, the lamp on the left") == 2);
    CHECK(ask(s, "facing the bed the lamp on the right") == 3);
    CHECK(ask(s, "the lamp to the left of the bed") == 2);
    CHECK(ask(s, "the lamp to the right of the bed") == 3);
    // With the back to the bed the sides swap.
    CHECK(ask(s, "with your back to the bed the lamp on the left") == 3);
}

TEST_CASE("left of a door with no viewpoint is judged facing that door from the room centre",
          "[agent][relations]") {
    Scene s = test::room_scene();
    // Doors on the -y and +y walls: the engine looks from the centre at their centroid, along +x.
    s.objects.push_back(box_object(1, "door", {-2.0f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "door", {2.5f, 2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    // Trash can 3 is left of door 2 for someone facing door 2, but on the engine's right; trash can 4
    // is right of door 1 for someone facing door 1, but on the engine's left.
    s.objects.push_back(box_object(3, "trash can", {1.75f, 2.7f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    s.objects.push_back(box_object(4, "trash can", {-2.75f, -2.7f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    CHECK(ask(s, "the trash can to the left of the door") == 3);
    CHECK(ask(s, "the trash can to the right of the door") == 4);
    // A named viewpoint is one frame for every anchor: facing the window on the +x wall, +y is left.
    s.objects.push_back(box_object(5, "window", {2.95f, 0.0f, 1.5f}, {0.1f, 1.2f, 1.0f}));
    CHECK(ask(s, "facing the window, the trash can to the left of the door") == 4);
    CHECK(ask(s, "the trash can to the left of the door") == 3);
}

TEST_CASE("the viewer frame follows the camera: looking along +y, +x is right", "[agent][relations]") {
    Camera c;
    c.eye = {0.0f, -3.0f, 1.5f};
    c.target = {0.0f, 3.0f, 1.0f};
    const ViewerFrame f = ViewerFrame::from_camera(c, "test");
    CHECK(f.lateral({1.0f, 0.0f, 0.0f}) > 0.0f);
    CHECK(f.lateral({-1.0f, 0.0f, 0.0f}) < 0.0f);
    CHECK(f.depth({0.0f, 2.0f, 0.0f}) > f.depth({0.0f, 0.0f, 0.0f}));
    CHECK(f.right.x == Approx(c.right().x).margin(1e-5));
}

TEST_CASE("distance relations measure the gap between boxes", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "door", {0.0f, -2.9f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "chair", {0.3f, -2.2f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {1.5f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "chair", {-2.0f, 2.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "the chair closest to the door") == 2);
    CHECK(ask(s, "the chair next to the door") == 2);
    CHECK(ask(s, "the chair farthest from the door") == 4);
    CHECK(ask(s, "the chair that is not next to the door, closest to the corner") == 4);
}

TEST_CASE("at the end of the table is off a short side, not along a long one", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "table", {0.0f, 0.0f, 0.4f}, {2.4f, 0.9f, 0.8f}));
    // Chair 2 sits beside the table's long side, nearer its centre than chair 3 at its end.
    s.objects.push_back(box_object(2, "chair", {0.6f, 0.75f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {1.5f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "chair", {-1.0f, -2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "this is a chair . it is at the end of the table .") == 3);
    CHECK(ask(s, "the chair at the head of the table") == 3);
    CHECK(ask(s, "the chair on the long side of the table") != 4);
}

TEST_CASE("along the table is beside a long side, within its length", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "table", {0.0f, 0.0f, 0.4f}, {2.4f, 0.9f, 0.8f}));
    // Chair 3 touches the table's end; chair 2 stands a little off its long side.
    s.objects.push_back(box_object(2, "chair", {0.9f, 0.8f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {1.45f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "the chair along the table") == 2);
    CHECK(ask(s, "the chair next to the table") == 3);
}

TEST_CASE("duplicate detections are one candidate when asked to be", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "chair", {-1.0f, 1.0f, 0.45f}, {0.3f, 0.3f, 0.5f})); // a fragment of 2
    s.objects.push_back(box_object(2, "chair", {-1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    const auto choose = [&](const ScoringParams& p) {
        OfflineAgent agent(p);
        const auto t = sg::test::ground_no_render(s, QueryText{"q", s.name, "the chair"}, agent);
        return t.predicted_id;
    };
    // Kept apart (the fragment overlaps by IoU 0.2 only), the first-listed box wins the tie.
    CHECK(choose(ScoringParams{}) == 1);
    ScoringParams p;
    p.duplicate_contained = 0.6f;
    CHECK(choose(p) == 2);
    // Two boxes of one chair by the default IoU rule: the larger stands for both.
    for (auto& o : s.objects)
        if (o.id == 1) o.box.size = {0.48f, 0.48f, 0.88f};
    CHECK(choose(ScoringParams{}) == 2);
    p = ScoringParams{};
    p.duplicate_iou = 0.0f;
    CHECK(choose(p) == 1);
}

TEST_CASE("between, on, under and above", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "table", {-2.0f, 0.0f, 0.4f}, {1.0f, 1.0f, 0.8f}));
    s.objects.push_back(box_object(2, "table", {2.0f, 0.0f, 0.4f}, {1.0f, 1.0f, 0.8f}));
    s.objects.push_back(box_object(3, "chair", {0.0f, 0.1f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "chair", {0.0f, 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(5, "box", {2.0f, 0.0f, 0.9f}, {0.3f, 0.3f, 0.2f}));   // on table 2
    s.objects.push_back(box_object(6, "box", {2.0f, 1.2f, 0.1f}, {0.3f, 0.3f, 0.2f}));   // on the floor
    s.objects.push_back(box_object(7, "box", {-2.0f, 0.0f, 0.15f}, {0.3f, 0.3f, 0.3f})); // under table 1
    CHECK(ask(s, "the chair between the two tables") == 3);
    CHECK(ask(s, "the box on the table") == 5);
    CHECK(ask(s, "the box on top of the table") == 5);
    CHECK(ask(s, "the box under the table") == 7);
    CHECK(ask(s, "the box on the floor next to the table") != 5);
}

TEST_CASE("superlatives, ordinals and negation", "[agent][relations]") {
    Scene s = test::room_scene();
    // A row of chairs along the +y wall, seen from the room centre: x increases to the right.
    for (int i = 0; i < 4; ++i)
        s.objects.push_back(box_object(10 + i, "chair", {-1.5f + float(i), 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(20, "box", {-2.0f, -2.0f, 0.1f}, {0.2f, 0.2f, 0.2f}));
    s.objects.push_back(box_object(21, "box", {0.0f, -2.0f, 0.3f}, {0.6f, 0.6f, 0.6f}));
    s.objects.push_back(box_object(22, "box", {2.0f, -2.0f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    s.objects.push_back(box_object(30, "door", {1.5f, 2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    CHECK(ask(s, "the largest box") == 21);
    CHECK(ask(s, "the smallest box") == 20);
    CHECK(ask(s, "facing the chairs, the second chair from the left") == 11);
    CHECK(ask(s, "facing the chairs it is the leftmost chair") == 10);
    CHECK(ask(s, "facing the chairs the chair on the far right") == 13);
    CHECK(ask(s, "the chair closest to the door") == 13);
    CHECK(ask(s, "facing the chairs the rightmost chair, not the one by the door") == 12);
}

TEST_CASE("across from the door is over the room from it, not the farthest corner", "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "door", {0.0f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "window", {0.0f, 2.95f, 1.5f}, {1.0f, 0.1f, 1.0f}));  // facing it
    s.objects.push_back(box_object(3, "window", {2.6f, 2.95f, 1.5f}, {0.6f, 0.1f, 1.0f}));  // far corner
    s.objects.push_back(box_object(4, "window", {2.95f, -2.0f, 1.5f}, {0.1f, 1.0f, 1.0f})); // beside it
    CHECK(ask(s, "the window across from the door") == 2);
    CHECK(ask(s, "the window opposite the door") == 2);
}

TEST_CASE("at the corner of the table is by a corner of its top, not in a room corner",
          "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "table", {0.0f, 0.0f, 0.4f}, {2.4f, 1.0f, 0.8f}));
    s.objects.push_back(box_object(2, "chair", {0.0f, 0.8f, 0.45f}, {0.5f, 0.5f, 0.9f}));   // mid long side
    s.objects.push_back(box_object(3, "chair", {1.35f, 0.65f, 0.45f}, {0.5f, 0.5f, 0.9f})); // at a corner
    s.objects.push_back(box_object(4, "chair", {-2.6f, -2.6f, 0.45f}, {0.5f, 0.5f, 0.9f})); // room corner
    CHECK(ask(s, "this is a black chair . it is at the corner of the table .") == 3);
    CHECK(ask(s, "the chair in the corner of the room") == 4);
}

TEST_CASE("a corner named by one side is either corner on that side", "[agent][relations]") {
    // Facing the bed (+y) from the room centre, both corners at x > 0 are on the right.
    Scene s = bedroom();
    // The far right corner: the near one is as far right, and used to be the only one tried.
    s.objects.push_back(box_object(5, "box", {2.6f, 2.6f, 0.2f}, {0.4f, 0.4f, 0.4f}));
    s.objects.push_back(box_object(6, "box", {2.6f, -0.5f, 0.2f}, {0.4f, 0.4f, 0.4f})); // mid right wall
    s.objects.push_back(box_object(7, "box", {-2.7f, 1.5f, 0.2f}, {0.4f, 0.4f, 0.4f})); // left wall
    CHECK(ask(s, "facing the bed the box in the right corner") == 5);
    CHECK(ask(s, "facing the bed the box in the far left corner") == 7);
}

TEST_CASE("a pillow on a bed below its headboard is on the bed", "[agent][relations]") {
    // The bed's box reaches up to its headboard; both pillows lie on the mattress, one by the headboard.
    const Object bed = box_object(1, "bed", {0.0f, 0.0f, 0.6f}, {2.0f, 1.6f, 1.2f});
    const Object by_headboard = box_object(2, "pillow", {-0.7f, 0.0f, 1.0f}, {0.4f, 0.6f, 0.2f});
    const Object mid_bed = box_object(3, "pillow", {0.2f, 0.3f, 0.75f}, {0.4f, 0.6f, 0.2f});
    const Object on_floor = box_object(4, "pillow", {1.6f, 1.4f, 0.1f}, {0.4f, 0.6f, 0.2f});
    const std::vector<const Object*> candidates{&by_headboard, &mid_bed, &on_floor}, anchors{&bed};
    Relation on;
    on.kind = RelationKind::On;
    on.anchors = {"bed"};
    const ViewerFrame viewer = ViewerFrame::standing_at({0.0f, -3.0f, 1.5f}, {0.0f, 0.0f, 0.5f}, "test");
    const Box room = bed.box;
    const ScoringParams params;
    const auto s = score_relation(on, {candidates, anchors, viewer, room, params});
    REQUIRE(s.size() == 3);
    CHECK(s[1] >= 0.75f * s[0]);
    CHECK(s[2] < 0.1f * s[0]);
}

TEST_CASE("second from the left among many counts within each row", "[agent][relations]") {
    // Two rows of four chairs seen from y = -3: the front row at y = 0, the back row at y = 2, shifted
    // left. Across the room the second from the left by bearing is the back row's first (5); within
    // the rows it is each row's second (2 and 6).
    std::vector<Object> chairs;
    for (int i = 0; i < 4; ++i)
        chairs.push_back(box_object(1 + i, "chair", {-1.5f + float(i), 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    for (int i = 0; i < 4; ++i)
        chairs.push_back(box_object(5 + i, "chair", {-2.0f + float(i), 2.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    std::vector<const Object*> candidates;
    for (const auto& c : chairs)
        candidates.push_back(&c);
    const std::vector<const Object*> none;
    Relation second;
    second.kind = RelationKind::Left;
    second.ordinal = 2;
    const ViewerFrame viewer = ViewerFrame::standing_at({0.0f, -3.0f, 1.5f}, {0.0f, 0.0f, 0.5f}, "test");
    const Box room{{0.0f, 0.0f, 1.5f}, {6.0f, 6.0f, 3.0f}};
    ScoringParams params;
    const auto rows = score_relation(second, {candidates, none, viewer, room, params});
    REQUIRE(rows.size() == 8);
    CHECK(rows[1] == Approx(1.0f));
    CHECK(rows[5] == Approx(1.0f));
    CHECK(rows[4] < 0.5f);
    // "The second from the right" in the same rows: each row's third.
    second.kind = RelationKind::Right;
    const auto right = score_relation(second, {candidates, none, viewer, room, params});
    CHECK(right[2] == Approx(1.0f));
    CHECK(right[6] == Approx(1.0f));
    // Few candidates, or the rows turned off: counted across all of them.
    params.row_pick_min = 0.0f;
    second.kind = RelationKind::Left;
    const auto across = score_relation(second, {candidates, none, viewer, room, params});
    CHECK(across[4] == Approx(1.0f));
    CHECK(across[1] < 0.5f);
    params.row_pick_min = 4.0f;
    const std::vector<const Object*> three{&chairs[0], &chairs[4], &chairs[5]};
    const auto few = score_relation(second, {three, none, viewer, room, params});
    CHECK(few[1] == Approx(1.0f)); // chair 5: second by bearing of the three
}

TEST_CASE("across from a door near a corner is the wall facing it and not the diagonal",
          "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "door", {-2.3f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "window", {-2.2f, 2.95f, 1.5f}, {0.8f, 0.1f, 1.0f})); // facing it
    s.objects.push_back(box_object(3, "window", {2.3f, 2.95f, 1.5f}, {0.8f, 0.1f, 1.0f}));  // the diagonal
    CHECK(ask(s, "the window across from the door") == 2);
}

TEST_CASE("the table closest to the door may be a desk when only one box is called table",
          "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "door", {0.0f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "desk", {0.5f, -2.0f, 0.4f}, {1.2f, 0.6f, 0.8f}));
    s.objects.push_back(box_object(3, "table", {-1.5f, 2.0f, 0.4f}, {1.2f, 0.8f, 0.8f}));
    // "The table closest to ..." implies more than one table: the detector called the other a desk.
    CHECK(ask(s, "the table closest to the door") == 2);
    OfflineAgent agent;
    const GroundingTrace t =
        sg::test::ground_no_render(s, QueryText{"q", s.name, "the table closest to the door"}, agent);
    CHECK(t.exchanges.back().meta["related_labels_widened"] == true);
    ScoringParams off;
    off.lone_label_gap = 1.0f;
    OfflineAgent strict(off);
    CHECK(sg::test::ground_no_render(s, QueryText{"q", s.name, "the table closest to the door"}, strict)
              .predicted_id == 3);
    // A description of the one table keeps the label.
    CHECK(ask(s, "the table is the closest to the door") == 3);
}

TEST_CASE("the middle one is between two others of its kind, not the one nearest their centre",
          "[agent][relations]") {
    Scene s = test::room_scene();
    // A row of three chairs along the +y wall, and two more by the opposite corner: chair 1, the row's
    // end, is the one nearest the centre of all five; chair 2 is the middle of its row.
    s.objects.push_back(box_object(1, "chair", {1.0f, 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(2, "chair", {1.8f, 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {2.6f, 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "chair", {-1.5f, -1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(5, "chair", {-2.3f, -2.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "the middle chair") == 2);
    // Two of its kind: no row, the one nearer the room's centre.
    Scene two = test::room_scene();
    two.objects.push_back(box_object(1, "chair", {0.3f, 0.2f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    two.objects.push_back(box_object(2, "chair", {2.0f, 2.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(two, "the chair in the middle") == 1);
}

TEST_CASE("in front of an object against a wall is its room side, whatever the viewer sees",
          "[agent][relations]") {
    Scene s = test::room_scene();
    // A desk against the +x wall. Chair 2 stands off its room side; chair 3 beside it along the wall,
    // nearer the viewer, who looks from the room's centre towards the desk, but not in front of it.
    s.objects.push_back(box_object(1, "desk", {2.6f, 1.5f, 0.4f}, {0.7f, 1.4f, 0.8f}));
    s.objects.push_back(box_object(2, "chair", {1.8f, 1.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {2.6f, 0.4f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "chair", {-2.0f, -2.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "the chair in front of the desk") == 2);
    CHECK(ask(s, "the chair behind the desk") != 2);
    // With the rule off, the viewer's frame takes chair 3, the nearer one: the case the rule is for.
    ScoringParams viewer_only;
    viewer_only.front_wall_m = 0.0f;
    OfflineAgent agent(viewer_only);
    const GroundingTrace t =
        sg::test::ground_no_render(s, QueryText{"q", s.name, "the chair in front of the desk"}, agent);
    CHECK(t.predicted_id == 3);
}

TEST_CASE("next to the door among doors leans away from a box much smaller than its label's others",
          "[agent][relations]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "door", {-1.5f, -2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    s.objects.push_back(box_object(2, "door", {1.5f, 2.95f, 1.0f}, {0.9f, 0.1f, 2.0f}));
    // A scrap of a door on the +x wall, a thirtieth of the others' volume.
    s.objects.push_back(box_object(3, "door", {2.9f, 0.0f, 1.0f}, {0.05f, 0.3f, 0.4f}));
    // Chair 10 stands 0.3 m off a whole door; chair 11 0.2 m off the scrap, a little nearer.
    s.objects.push_back(box_object(10, "chair", {-1.5f, -2.35f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(11, "chair", {2.425f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(12, "chair", {-1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    CHECK(ask(s, "the chair next to the door") == 10);
    CHECK(ask(s, "the chair closest to the door") == 10);
    // Without the lean the scrap's neighbour wins: the scene does test it.
    ScoringParams plain;
    plain.small_anchor_m = 0.0f;
    OfflineAgent agent(plain);
    const GroundingTrace t =
        sg::test::ground_no_render(s, QueryText{"q", s.name, "the chair next to the door"}, agent);
    CHECK(t.predicted_id == 11);
    // The lean is capped: a scrap still beats a whole door that is much farther.
    for (auto& o : s.objects)
        if (o.id == 10) o.box.center.y = -1.5f; // now 1.15 m off door 1
    CHECK(ask(s, "the chair next to the door") == 11);
}
