#include "render/renderer.h"
#include "scene/procedural.h"
#include "snapshot_helpers.h"
#include "view/strategy.h"

#include <catch2/catch.hpp>

using namespace sg;

namespace {
Camera test_camera(const Scene& s) {
    ViewOptions o;
    o.width = 400;
    o.height = 300;
    return query_aligned_camera(s.bounds(), s.bounds().center, s.find(1)->box.center, o);
}

double share_of_color(const ImageRgb& img, Rgb8 c, int tol) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - c.x) <= tol && std::abs(p[1] - c.y) <= tol && std::abs(p[2] - c.z) <= tol)
                ++n;
        }
    return double(n) / (double(img.width) * img.height);
}
} // namespace

TEST_CASE("points render matches its golden", "[render][snapshot]") {
    const Scene s = make_procedural_room();
    auto r = make_renderer("osmesa");
    RenderOptions o;
    o.mode = RenderMode::Points;
    const RenderResult out = r->render(s, test_camera(s), o);
    CHECK(out.mode == RenderMode::Points);
    test::require_matches_golden(out.color, "points");
}

TEST_CASE("mesh render matches its golden and the table is where the camera looks", "[render][snapshot]") {
    const Scene s = make_procedural_room();
    auto r = make_renderer();
    const Camera cam = test_camera(s);
    const RenderResult out = r->render(s, cam, RenderOptions{}); // auto picks the mesh
    CHECK(out.mode == RenderMode::Mesh);
    // The table top faces up and is brown; its centre is the look-at point, in the image centre.
    const uint8_t* p = out.color.at(200, 150);
    CHECK(p[0] > p[2] + 30);
    // Depth at the centre is where the central ray meets the table top (the camera aims at the box centre).
    const float top_z = s.find(1)->box.max().z;
    CHECK(out.depth.at(200, 150) == Approx((top_z - cam.eye.z) / cam.forward().z).margin(0.02));
    test::require_matches_golden(out.color, "mesh");
}

TEST_CASE("boxes render (layout) matches its golden", "[render][snapshot]") {
    Scene s = make_procedural_room();
    s.points = {};
    s.mesh.reset(); // a boxes-only scene, like a bare OLT
    auto r = make_renderer();
    const RenderResult out = r->render(s, test_camera(s), RenderOptions{});
    CHECK(out.mode == RenderMode::Boxes);
    CHECK(share_of_color(out.color, {255, 255, 255}, 0) < 0.9);
    test::require_matches_golden(out.color, "boxes");
}

TEST_CASE("boxes render with a see-through cabinet around the table matches its golden",
          "[render][snapshot]") {
    Scene s = make_procedural_room();
    s.points = {};
    s.mesh.reset();
    Object cabinet; // holds the table, so the table and its chairs show through it
    cabinet.id = 900;
    cabinet.label = "cabinet";
    cabinet.box = Box{s.find(1)->box.center, s.find(1)->box.size * glm::vec3(1.6f, 1.6f, 1.4f)};
    s.objects.push_back(cabinet);
    const RenderResult out = make_renderer()->render(s, test_camera(s), RenderOptions{});
    test::require_matches_golden(out.color, "boxes_see_through");
}

TEST_CASE("ceiling cut removes the ceiling seen from above", "[render][snapshot]") {
    const Scene s = make_procedural_room();
    ViewOptions vo;
    vo.width = 400;
    vo.height = 300;
    const Camera bev = static_camera(ViewStrategy::BirdsEye, s.bounds(), vo);
    auto r = make_renderer();
    RenderOptions o;
    o.ceiling_cut = false;
    const RenderResult closed = r->render(s, bev, o);
    o.ceiling_cut = true;
    const RenderResult open = r->render(s, bev, o);
    // Without the cut the view stops at the ceiling; with it, it reaches the table and the floor.
    const float ceiling_depth = bev.eye.z - s.bounds().max().z;
    CHECK(closed.depth.at(200, 150) == Approx(ceiling_depth).margin(0.05));
    CHECK(open.depth.at(200, 150) > ceiling_depth + 1.5f);
    CHECK(closed.color.pixels != open.color.pixels);
    CHECK(open.clip_z == Approx(s.bounds().max().z - 0.3f));
    test::require_matches_golden(open.color, "ceiling_cut");
}

TEST_CASE("the same scene renders identically twice", "[render]") {
    const Scene s = make_procedural_room();
    auto r = make_renderer();
    const Camera cam = test_camera(s);
    RenderOptions o;
    o.mode = RenderMode::Points;
    const auto a = r->render(s, cam, o), b = r->render(s, cam, o);
    CHECK((a.color.pixels == b.color.pixels)); // no expansion of a million pixels
    CHECK((a.depth.meters == b.depth.meters)); // no expansion of a million pixels
}

TEST_CASE("texture ablation draws geometry in one grey", "[render]") {
    const Scene s = make_procedural_room();
    auto r = make_renderer();
    RenderOptions o;
    o.mode = RenderMode::Points;
    o.texture = false;
    const auto out = r->render(s, test_camera(s), o);
    for (int y = 0; y < out.color.height; y += 7)
        for (int x = 0; x < out.color.width; x += 7) {
            const uint8_t* p = out.color.at(x, y);
            CHECK((p[0] == p[1] && p[1] == p[2]));
        }
}

TEST_CASE("asking for a mesh the scene does not have is a clear error", "[render][errors]") {
    Scene s = make_procedural_room();
    s.mesh.reset();
    auto r = make_renderer();
    RenderOptions o;
    o.mode = RenderMode::Mesh;
    CHECK_THROWS_WITH(r->render(s, test_camera(s), o), Catch::Contains("has no mesh"));
    CHECK_THROWS_WITH(make_renderer("vulkan"), Catch::Contains("unknown renderer backend"));
}
