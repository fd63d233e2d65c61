#include "synth/compose.h"
#include "synth/layout.h"
#include "synth/shell.h"
#include "util/error.h"

#include <catch2/catch.hpp>

using namespace sg::synth;

namespace {
Piece block(const std::string& label, glm::vec3 lo, glm::vec3 hi) {
    return procedural_piece(label, box_model(label, {{lo, hi, glm::vec3(0.5f)}}));
}
} // namespace

TEST_CASE("boxes overlap only when interiors intersect, touching is allowed", "[synth][layout]") {
    const sg::Box a{{0, 0, 0.5f}, {1, 1, 1}};
    CHECK(boxes_overlap(a, sg::Box{{0.5f, 0.5f, 0.5f}, {1, 1, 1}}));
    CHECK_FALSE(boxes_overlap(a, sg::Box{{1, 0, 0.5f}, {1, 1, 1}}));           // side by side
    CHECK_FALSE(boxes_overlap(a, sg::Box{{0, 0, 1.25f}, {0.2f, 0.2f, 0.5f}})); // resting on top
}

TEST_CASE("layout refuses interpenetrating, outside and keep-out placements", "[synth][layout]") {
    Room room;
    room.width = 4;
    room.depth = 3;
    Layout L(room);
    const Piece table = block("table", {-0.5f, -0.4f, 0}, {0.5f, 0.4f, 0.75f});
    const Piece cup = block("cup", {-0.05f, -0.05f, 0}, {0.05f, 0.05f, 0.1f});
    auto t = L.add(table, 0, {2, 1.5f, 0});
    REQUIRE(t);
    CHECK_FALSE(L.add(table, 1, {2.3f, 1.5f, 0})); // through the first table
    CHECK_FALSE(L.add(table, 0, {3.7f, 1.5f, 0})); // through the east wall
    CHECK(L.add(table, 1, {3.0f, 1.5f, 0}));       // touching side by side is fine
    Rng rng(3);
    auto c = L.on_top(*t, cup, rng);
    REQUIRE(c);
    CHECK(L.item(*c).box.min().z == Approx(0.75f));
    CHECK(L.item(*c).support == *t);
    L.keep_out(sg::Box::from_min_max({0, 0, 0}, {1, 1, 2}));
    CHECK_FALSE(L.add(cup, 0, {0.5f, 0.5f, 0}));
    // A wall piece faces into the room: against the north wall (2) it faces -y.
    auto w = L.against_wall(block("cabinet", {-0.4f, -0.2f, 0}, {0.4f, 0.2f, 1}), 2, 1.0f);
    REQUIRE(w);
    CHECK(front_dir(L.item(*w).yaw) == glm::vec2(0, -1));
    CHECK(L.item(*w).box.max().y == Approx(2.99f));
}

TEST_CASE("a viewer facing an anchor has its +x side on the right", "[synth][layout]") {
    Room room;
    Layout L(room);
    const Piece bed = block("bed", {-0.7f, -1, 0}, {0.7f, 1, 0.6f});
    const Piece ns = block("nightstand", {-0.2f, -0.2f, 0}, {0.2f, 0.2f, 0.5f});
    auto b = L.against_wall(bed, 2, 2.0f); // headboard north, faces -y: the viewer looks +y, right is +x
    REQUIRE(b);
    auto r = L.beside(*b, ns, +1, 0.05f);
    auto l = L.beside(*b, ns, -1, 0.05f);
    REQUIRE((r && l));
    CHECK(L.item(*r).box.center.x > 2.0f);
    CHECK(L.item(*l).box.center.x < 2.0f);
    CHECK(L.item(*r).box.max().y == Approx(L.item(*b).box.max().y)); // backs aligned
    std::vector<Placed> items = L.items();
    CHECK_NOTHROW(check_no_interpenetration(items));
    items.push_back(items[1]);
    CHECK_THROWS_WITH(check_no_interpenetration(items), Catch::Contains("interpenetrate"));
}

TEST_CASE("chairs around a table face it and keep clear of it", "[synth][layout]") {
    Room room;
    room.width = 6;
    room.depth = 5;
    Layout L(room);
    auto t = L.add(block("table", {-1.1f, -0.5f, 0}, {1.1f, 0.5f, 0.74f}), 0, {3, 2.5f, 0});
    const Piece chair = block("chair", {-0.22f, -0.25f, 0}, {0.22f, 0.25f, 0.9f});
    Rng rng(5);
    const auto chairs = L.around_table(
        *t, [&] { return chair; }, 8, 0.1f, rng);
    CHECK(chairs.size() >= 6);
    for (int id : chairs) {
        const auto& c = L.item(id);
        const glm::vec2 to_table = glm::vec2(3, 2.5f) - glm::vec2(c.box.center);
        CHECK(glm::dot(front_dir(c.yaw), to_table) > 0);
        CHECK(sg::gap(c.box, L.item(*t).box) >= 0.09f);
    }
}
