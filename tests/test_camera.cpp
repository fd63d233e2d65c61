#include "view/camera.h"
#include "view/strategy.h"

#include <catch2/catch.hpp>

using namespace sg;

TEST_CASE("project then unproject returns the world point", "[camera]") {
    Camera c;
    c.eye = {1.0f, -2.0f, 1.6f};
    c.target = {0.3f, 1.0f, 0.4f};
    c.width = 640;
    c.height = 480;
    c.fov_y_deg = 70.0f;
    for (const glm::vec3 p :
         {glm::vec3(0.3f, 1.0f, 0.4f), glm::vec3(-1.0f, 2.0f, 0.0f), glm::vec3(2.0f, 0.5f, 2.2f)}) {
        const glm::vec3 q = c.project(p);
        REQUIRE(q.z > 0.0f);
        const glm::vec3 back = c.unproject(q);
        CHECK(back.x == Approx(p.x).margin(1e-4));
        CHECK(back.y == Approx(p.y).margin(1e-4));
        CHECK(back.z == Approx(p.z).margin(1e-4));
    }
    // The look-at target lands in the image centre.
    const glm::vec3 centre = c.project(c.target);
    CHECK(centre.x == Approx(320.0f));
    CHECK(centre.y == Approx(240.0f));
}

TEST_CASE("look-at basis is orthonormal and right-handed, with +z up in the image", "[camera]") {
    Camera c;
    c.eye = {0, 0, 1.5f};
    c.target = {0, 3, 1.5f};
    CHECK(glm::length(c.right()) == Approx(1.0f));
    CHECK(glm::dot(c.right(), c.forward()) == Approx(0.0f).margin(1e-6));
    CHECK(glm::dot(c.true_up(), c.forward()) == Approx(0.0f).margin(1e-6));
    // Looking along +y with +z up, +x is to the right.
    CHECK(c.right().x == Approx(1.0f));
    // A point above the target is above the image centre (smaller y).
    CHECK(c.project({0, 3, 2.5f}).y < c.project({0, 3, 1.5f}).y);
    CHECK(c.project({1, 3, 1.5f}).x > c.project({0, 3, 1.5f}).x);
}

TEST_CASE("OpenCV-style pose maps the eye to the origin and the target onto +z", "[camera]") {
    Camera c;
    c.eye = {1, 2, 3};
    c.target = {2, 4, 2};
    const glm::mat3 R = c.rotation_cv();
    const glm::vec3 T = c.translation_cv();
    const glm::vec3 eye_cam = R * c.eye + T;
    CHECK(glm::length(eye_cam) == Approx(0.0f).margin(1e-5));
    const glm::vec3 tgt = R * c.target + T;
    CHECK(tgt.x == Approx(0.0f).margin(1e-5));
    CHECK(tgt.y == Approx(0.0f).margin(1e-5));
    CHECK(tgt.z == Approx(glm::length(c.target - c.eye)));
}

TEST_CASE("query-aligned camera looks at the anchor from behind the scene centre", "[camera][view]") {
    const Box bounds{{0, 0, 1.3f}, {6, 4, 2.6f}};
    const glm::vec3 anchor{2.0f, 1.0f, 0.5f};
    ViewOptions o;
    const Camera c = query_aligned_camera(bounds, bounds.center, anchor, o);
    CHECK(c.target == anchor);
    // Moved back: the eye is on the far side of the centre from the anchor, and raised.
    const glm::vec2 to_anchor = glm::normalize(glm::vec2(anchor.x, anchor.y));
    CHECK(glm::dot(glm::vec2(c.eye.x, c.eye.y), to_anchor) == Approx(-o.back_m));
    CHECK(c.eye.z == Approx(bounds.min().z + o.eye_height_m + o.rise_m));
    const glm::vec3 p = c.project(anchor);
    CHECK(p.x == Approx(500.0f));
    CHECK(p.y == Approx(500.0f));
    // The release's placement mirrors the anchor through the centre.
    o.placement = Placement::Release;
    const Camera r = query_aligned_camera(bounds, bounds.center, anchor, o);
    const glm::vec3 centre(0.0f, 0.0f, bounds.min().z + o.eye_height_m);
    CHECK(glm::length(r.eye - (2.0f * centre - anchor)) == Approx(0.0f).margin(1e-5));
}

TEST_CASE("static strategies are chosen by name", "[view]") {
    CHECK(parse_view_strategy("bev") == ViewStrategy::BirdsEye);
    CHECK(parse_view_strategy("corner2center") == ViewStrategy::Corner2Center);
    CHECK_THROWS_WITH(parse_view_strategy("sideways"), Catch::Contains("unknown view strategy"));
    const Box bounds{{0, 0, 1.3f}, {6, 4, 2.6f}};
    const Camera bev = static_camera(ViewStrategy::BirdsEye, bounds, {});
    // The whole footprint is in view from above.
    for (const glm::vec3 corner : {bounds.min(), glm::vec3(bounds.max().x, bounds.max().y, 0.0f)}) {
        const glm::vec3 q = bev.project(corner);
        CHECK(q.x >= 0.0f);
        CHECK(q.x <= 1000.0f);
        CHECK(q.y >= 0.0f);
        CHECK(q.y <= 1000.0f);
    }
}
