// Colour comes from the object's own points when the scene has them; boxes-only scenes know no colour.
#include "agent/attributes.h"
#include "agent/offline_agent.h"
#include "ground_no_render.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::box_object;

namespace {
// Two chairs, one painted red and one blue, 50 points each inside their boxes.
Scene painted_chairs() {
    Scene s = test::room_scene();
    const std::pair<glm::vec3, Rgb8> chairs[] = {{{-1.0f, 0.0f, 0.45f}, Rgb8(200, 30, 30)},
                                                 {{1.0f, 0.0f, 0.45f}, Rgb8(30, 40, 200)}};
    int id = 1;
    for (const auto& [centre, colour] : chairs) {
        Object o = box_object(id++, "chair", centre, {0.5f, 0.5f, 0.9f});
        for (int k = 0; k < 50; ++k) {
            o.point_indices.push_back(uint32_t(s.points.positions.size()));
            s.points.positions.push_back(centre +
                                         glm::vec3(0.01f * float(k % 5), 0.01f * float(k / 5), 0.0f));
            s.points.colors.push_back(colour);
        }
        s.objects.push_back(o);
    }
    return s;
}

std::optional<int> ask(const Scene& s, const std::string& utterance) {
    OfflineAgent agent;
    return sg::test::ground_no_render(s, QueryText{"q", s.name, utterance}, agent).predicted_id;
}
} // namespace

TEST_CASE("colour names from points", "[agent][attributes]") {
    const Scene s = painted_chairs();
    CHECK(object_color_name(s, *s.find(1)) == "red");
    CHECK(object_color_name(s, *s.find(2)) == "blue");
    CHECK(object_color_name(s, *s.find(100)).empty()); // no points: unknown
    CHECK(colors_agree("grey", "gray"));
    CHECK(colors_agree("tan", "beige"));
    CHECK_FALSE(colors_agree("red", "blue"));
}

TEST_CASE("a colour word picks the object of that colour", "[agent][attributes]") {
    const Scene s = painted_chairs();
    CHECK(ask(s, "the blue chair") == 2);
    CHECK(ask(s, "the red chair") == 1);
    CHECK(ask(s, "the chair that is not blue") == 1);
    CHECK(ask(s, "this chair is blue") == 2);
}

TEST_CASE("without points colour counts for nothing", "[agent][attributes]") {
    Scene s = painted_chairs();
    s.points = {};
    for (auto& o : s.objects)
        o.point_indices.clear();
    OfflineAgent agent;
    const auto t = sg::test::ground_no_render(s, QueryText{"q", s.name, "the blue chair"}, agent);
    CHECK(t.exchanges.back().meta["colors_known"] == false);
}

TEST_CASE("size words: a round table is about as wide as long", "[agent][attributes]") {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "table", {-1.0f, 0.0f, 0.4f}, {0.8f, 0.8f, 0.8f}));
    s.objects.push_back(box_object(2, "table", {1.0f, 0.0f, 0.4f}, {2.0f, 0.8f, 0.8f}));
    CHECK(ask(s, "the round table") == 1);
    CHECK(ask(s, "the rectangular table") == 2);
    CHECK(ask(s, "the long table") == 2);
}
