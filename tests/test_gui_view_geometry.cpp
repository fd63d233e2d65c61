// The inspector's view geometry: overlay lines clipped at the near plane and the image edge, the orbit
// camera, and picking an object from a depth image.
#include "view/cutaway.h"
#include "view/overlay_geometry.h"
#include "view3d/orbit_camera.h"
#include "view3d/picking.h"

#include <catch2/catch.hpp>

using namespace sg;
using namespace sg::ui;

namespace {
Camera looking_along_y() {
    Camera c;
    c.eye = {0, -3, 1};
    c.target = {0, 0, 1};
    c.width = 400;
    c.height = 300;
    return c;
}
} // namespace

TEST_CASE("a segment wholly behind the camera draws nothing, one crossing the near plane is cut") {
    const Camera c = looking_along_y();
    CHECK_FALSE(project_segment(c, {0, -5, 1}, {1, -4, 1}).has_value());
    const auto s = project_segment(c, {0, -5, 1}, {0, 2, 1});
    REQUIRE(s.has_value());
    // The visible end projects to the image centre; the cut end stays finite.
    CHECK(s->b.x == Approx(200.0f).margin(0.5f));
    CHECK(std::isfinite(s->a.x));
    CHECK(std::isfinite(s->a.y));
}

TEST_CASE("a box in front of the camera has twelve edges and a frustum has nine lines") {
    const Camera c = looking_along_y();
    CHECK(box_outline(c, Box{{0, 0, 1}, {1, 1, 1}}).size() == 12);
    Camera shown = c;
    shown.eye = {1, -1, 1.5f};
    CHECK(frustum_outline(c, shown, 0.5f).size() == 9);
    const auto top = label_anchor(c, Box{{0, 0, 1}, {1, 1, 1}});
    REQUIRE(top.has_value());
    CHECK(top->y < 150.0f); // the top face is above the image centre
}

TEST_CASE("clip_to_rect keeps the inside part of a segment and rejects one outside") {
    Segment2 s{{-100, 50}, {300, 50}};
    REQUIRE(clip_to_rect(s, {0, 0}, {200, 100}));
    CHECK(s.a.x == Approx(0.0f));
    CHECK(s.b.x == Approx(200.0f));
    Segment2 out{{-10, -10}, {-5, -20}};
    CHECK_FALSE(clip_to_rect(out, {0, 0}, {200, 100}));
}

TEST_CASE("the orbit camera frames a box, zooms toward it and keeps +z up") {
    OrbitCamera o;
    const Box room{{1, 2, 1.3f}, {5, 4, 2.6f}};
    o.frame(room);
    const Camera c = o.camera(800, 600);
    CHECK(glm::length(c.target - room.center) < 1e-4f);
    CHECK(c.true_up().z > 0.0f);
    const float d = o.distance();
    o.zoom(2.0f);
    CHECK(o.distance() < d);
    o.frame(Box{{0, 0, 0}, {0.5f, 0.5f, 0.5f}}, true);
    int steps = 0;
    while (o.update(0.05f))
        ++steps;
    CHECK(steps > 3); // a flight, not a jump
    CHECK(glm::length(o.target()) < 1e-4f);
}

TEST_CASE("picking returns the smallest box around the depth-buffer point") {
    Scene s;
    s.objects.push_back({1, "sofa", Box{{0, 0, 0.5f}, {2, 1, 1}}, {}});
    s.objects.push_back({2, "pillow", Box{{0, 0, 0.5f}, {0.4f, 0.4f, 0.4f}}, {}});
    Camera c = looking_along_y();
    c.eye = {0, -3, 0.5f};
    c.target = {0, 0, 0.5f};
    DepthImage depth;
    depth.width = c.width;
    depth.height = c.height;
    depth.meters.assign(size_t(c.width) * c.height, 0.0f);
    depth.meters[size_t(150) * c.width + 200] = 3.0f; // the centre pixel sees the point (0, 0, 0.5)
    CHECK(pick_object(s, c, depth, {200.5f, 150.5f}) == 2);
    CHECK_FALSE(pick_object(s, c, depth, {10, 10}).has_value()); // background
}

TEST_CASE("flying to an object in a room keeps the eye inside the room, facing from its middle") {
    OrbitCamera o;
    const Box room{{0, 0, 1.3f}, {5, 4, 2.6f}};
    const Box chair{{0.35f, -1.6f, 0.47f}, {0.45f, 0.45f, 0.95f}}; // near the y = -2 wall
    o.fly_to_object(chair, room);
    while (o.update(0.1f)) {
    }
    const Camera c = o.camera(800, 600);
    CHECK(room.contains(c.eye));
    CHECK(c.eye.y > chair.center.y); // on the room's side of the chair, not behind the wall
}

namespace {
// Whether every corner of the box projects inside the camera's image.
bool all_corners_inside(const Camera& c, const Box& b) {
    const glm::vec3 lo = b.min(), hi = b.max();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
        const glm::vec3 s = c.project(p);
        if (s.z <= 0.0f || s.x < 0.0f || s.y < 0.0f || s.x > float(c.width) || s.y > float(c.height))
            return false;
    }
    return true;
}
} // namespace

TEST_CASE("Home is one fixed angle with the whole room in view, wherever the view was turned") {
    const Box room{{1, 2, 1.3f}, {5, 4, 2.6f}};
    OrbitCamera a, b;
    a.home(room, 800.0f / 600.0f, false);
    b.orbit(300.0f, -80.0f); // turned and tilted by the user
    b.zoom(6.0f);
    b.home(room, 800.0f / 600.0f);
    while (b.update(0.05f)) {
    }
    const Camera ca = a.camera(800, 600), cb = b.camera(800, 600);
    CHECK(glm::length(ca.eye - cb.eye) < 1e-3f);
    CHECK(all_corners_inside(ca, room));
    OrbitCamera tall;
    tall.home(room, 600.0f / 800.0f, false);
    CHECK(all_corners_inside(tall.camera(600, 800), room)); // a tall view too: nothing of the room cropped
    // The old reset (frame) kept the angle and cropped the room at a wide view.
    OrbitCamera f;
    f.frame(room);
    CHECK_FALSE(all_corners_inside(f.camera(800, 600), room));
}

TEST_CASE("show_all frames two objects in opposite corners together") {
    const Box left{{-2, -1.5f, 0.5f}, {0.6f, 0.6f, 1}}, right{{2, 1.5f, 0.4f}, {0.5f, 0.5f, 0.8f}};
    OrbitCamera o;
    o.fly_to_object(left, Box{{0, 0, 1.3f}, {5, 4, 2.6f}});
    while (o.update(0.05f)) {
    }
    o.show_all(left.united(right), 800.0f / 600.0f);
    while (o.update(0.05f)) {
    }
    const Camera c = o.camera(800, 600);
    CHECK(all_corners_inside(c, left));
    CHECK(all_corners_inside(c, right));
}

TEST_CASE("the cutaway leaves out the walls on the camera's side, not the objects or the floor there") {
    Scene s;
    const Box room{{0, 0, 1.25f}, {4, 4, 2.5f}};
    auto add = [&](glm::vec3 p) {
        s.points.positions.push_back(p);
        s.points.colors.push_back({200, 200, 200});
    };
    add({-1.98f, 0.0f, 1.2f}); // the -x wall
    add({1.98f, 0.0f, 1.2f});  // the +x wall
    add({0.0f, -1.98f, 1.2f}); // the -y wall
    add({-1.9f, 0.5f, 0.01f}); // the floor by the -x wall
    add({-1.8f, 1.0f, 0.8f});  // a wardrobe against the -x wall
    add({0.0f, 0.0f, 0.5f});   // the middle of the room
    Object wardrobe;
    wardrobe.id = 1;
    wardrobe.label = "wardrobe";
    wardrobe.box = {{-1.7f, 1.0f, 1.0f}, {0.6f, 1.0f, 2.0f}};
    s.objects.push_back(wardrobe);
    CHECK(sides_facing(room, {-6, 0.5f, 3}) == 1);
    CHECK(sides_facing(room, {-6, -6, 3}) == (1 | 4));
    CHECK(sides_facing(room, {0, 0, 9}) == 0); // from straight above: nothing in the way
    CHECK(sides_facing(room, {0.5f, 0.5f, 1}) == 0);
    const Scene cut = cut_walls(s, room, 1);
    CHECK(cut.points.size() == 5); // only the -x wall point went
    for (const auto& p : cut.points.positions)
        CHECK(p != glm::vec3(-1.98f, 0.0f, 1.2f));
    CHECK(cut.objects.size() == 1);
    CHECK(cut_walls(s, room, 1 | 4).points.size() == 4);
    // Faces: the -x wall as one large triangle whose centre falls inside the wardrobe standing against
    // it, the wardrobe's own back face, and a floor triangle along that wall.
    Mesh m;
    m.positions = {{-2, -2, 0},          {-2, 2, 0},           {-2, 2, 2.5f},        // wall
                   {-1.99f, 0.6f, 0.1f}, {-1.99f, 1.4f, 0.1f}, {-1.99f, 1.4f, 1.9f}, // wardrobe back
                   {-2, -2, 0},          {-1.9f, 2, 0},        {-1.9f, -2, 0}};      // floor
    m.colors.assign(m.positions.size(), Rgb8(200, 200, 200));
    m.faces = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    s.mesh = m;
    const Scene cut_mesh = cut_walls(s, room, 1);
    REQUIRE(cut_mesh.mesh);
    CHECK(cut_mesh.mesh->faces == std::vector<glm::uvec3>{{3, 4, 5}, {6, 7, 8}});
}
