// Layout renders (boxes only, as for a bare OLT) a model can read: a floor, see-through boxes that do not
// hide what they hold, and a depth image in which the objects inside such a box pass the visibility test.
#include "prompt/visibility.h"
#include "render/box_layout.h"
#include "render/renderer.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

using namespace sg;
using test::box_object;

namespace {

// A bookshelf (2 m wide, 2 m tall, 0.5 m deep) with a book on its middle shelf, a chair in front of it
// and a cup hidden behind a crate (two solid boxes, neither holding the other).
Scene shelf_scene() {
    Scene s;
    s.name = "shelf";
    s.objects.push_back(box_object(1, "bookshelf", {0, 0, 1.0f}, {2.0f, 0.5f, 2.0f}));
    s.objects.push_back(box_object(2, "book", {0.3f, 0, 1.0f}, {0.25f, 0.3f, 0.3f}));
    s.objects.push_back(box_object(3, "crate", {-2.0f, -1.0f, 0.4f}, {0.8f, 0.8f, 0.8f}));
    s.objects.push_back(box_object(4, "cup", {-2.0f, -0.3f, 0.1f}, {0.15f, 0.15f, 0.2f}));
    return s;
}

Camera front_camera(const glm::vec3& eye = {0, -4.0f, 1.2f}) {
    Camera c;
    c.eye = eye;
    c.target = {-0.5f, 0, 0.8f};
    c.width = c.height = 400;
    return c;
}

int visible_pixels(const Scene& s, const RenderResult& r, int id) {
    VisibilityOptions vo;
    vo.use_box_samples = true;
    vo.clip_z = r.clip_z;
    return compute_visibility(s, r.camera, r.depth, {id}, vo).front().visible_pixels;
}

} // namespace

TEST_CASE("boxes that hold a smaller object, are room-scale or large are see-through", "[render][layout]") {
    Scene s = shelf_scene();
    s.objects.push_back(box_object(5, "chair", {3, 0, 0.5f}, {0.6f, 0.6f, 1.0f}));
    s.objects.push_back(box_object(6, "chair", {3.2f, 0, 0.5f}, {0.6f, 0.6f, 1.0f})); // overlaps 5
    s.objects.push_back(box_object(7, "kitchen counter", {0, 3, 0.45f}, {3.0f, 0.6f, 0.9f}));
    s.objects.push_back(box_object(8, "bed", {-3, 3, 0.3f}, {2.0f, 1.4f, 0.6f}));   // 2.8 m^2
    s.objects.push_back(box_object(9, "desk", {-3, -3, 0.4f}, {1.6f, 0.8f, 0.8f})); // 1.28 m^2
    const std::vector<bool> glass = see_through_boxes(s.objects);
    CHECK(glass == std::vector<bool>{true, false, false, false, false, false, true, true, false});
}

TEST_CASE("a see-through box lets the markers of what it holds pass, solid boxes still hide",
          "[render][layout]") {
    const Scene s = shelf_scene();
    for (const char* backend : {"cpu", "osmesa"}) {
        INFO(backend);
        auto r = make_renderer(backend)->render(s, front_camera(), RenderOptions{});
        REQUIRE(r.mode == RenderMode::Boxes);
        CHECK(visible_pixels(s, r, 2) > 150); // the book inside the shelf (about 250 px)
        CHECK(visible_pixels(s, r, 1) > 500); // and the shelf around it, where nothing solid is
        CHECK(visible_pixels(s, r, 3) > 500);
        CHECK(visible_pixels(s, r, 4) == 0); // behind the solid crate: the depth test still works

        // The book shows through the shelf's face, tinted, at its own depth.
        const glm::vec3 p = r.camera.project(s.find(2)->box.center - glm::vec3(0, 0.15f, 0));
        Scene without_shelf = s;
        without_shelf.objects.erase(without_shelf.objects.begin());
        const RenderResult bare =
            make_renderer(backend)->render(without_shelf, front_camera(), RenderOptions{});
        const uint8_t *tinted = r.color.at(int(p.x), int(p.y)), *book = bare.color.at(int(p.x), int(p.y));
        int diff = 0;
        for (int k = 0; k < 3; ++k) {
            diff += std::abs(int(tinted[k]) - int(book[k]));
            CHECK(std::abs(int(tinted[k]) - int(book[k])) <= 80); // about a third of the way to the glass
        }
        CHECK(diff > 0);
        CHECK(r.depth.at(int(p.x), int(p.y)) == Approx(p.z).epsilon(0.03));
    }
}

TEST_CASE("the layout stands on a floor that hides nothing and is not in the depth image",
          "[render][layout]") {
    const Scene s = shelf_scene();
    auto r = make_renderer("cpu")->render(s, front_camera(), RenderOptions{});
    // A floor point in front of the shelf, away from every box.
    const glm::vec3 p = r.camera.project({1.2f, -0.8f, 0.0f});
    const uint8_t* px = r.color.at(int(p.x), int(p.y));
    for (int k = 0; k < 3; ++k) // light grey, not the white background
        CHECK((px[k] > 150 && px[k] < 240));
    CHECK(r.depth.at(int(p.x), int(p.y)) == 0.0f);
    // From below, no floor: it would cover the boxes.
    Camera below = front_camera({0, -4.0f, -1.0f});
    const RenderResult under = make_renderer("cpu")->render(s, below, RenderOptions{});
    const glm::vec3 q = under.camera.project({1.2f, -0.8f, 0.0f});
    CHECK(under.color.at(int(q.x), int(q.y))[0] == 255);
}

TEST_CASE("an eye inside a box sees out of it", "[render][layout]") {
    Scene s = shelf_scene();
    // A crate around the eye: its faces all face away from the eye, so none is drawn.
    s.objects.push_back(box_object(9, "box", {0, -4.0f, 1.2f}, {0.5f, 0.5f, 0.5f}));
    for (const char* backend : {"cpu", "osmesa"}) {
        INFO(backend);
        auto r = make_renderer(backend)->render(s, front_camera(), RenderOptions{});
        CHECK(visible_pixels(s, r, 3) > 500);
        CHECK(visible_pixels(s, r, 9) == 0);
    }
}
