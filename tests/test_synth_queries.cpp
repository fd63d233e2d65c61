#include "synth/queries.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace sg::synth;

namespace {
QueryObject obj(int id, const std::string& label, glm::vec3 c, glm::vec3 s, int yaw = 0,
                std::string color = "gray") {
    QueryObject o;
    o.id = id;
    o.label = label;
    o.box = {c, s};
    o.yaw = yaw;
    o.color = std::move(color);
    o.color_share = 0.8f;
    return o;
}
bool has(const std::vector<QueryCandidate>& q, const std::string& text, int target) {
    return std::any_of(q.begin(), q.end(),
                       [&](const auto& c) { return c.utterance == text && c.target == target; });
}
bool has_text(const std::vector<QueryCandidate>& q, const std::string& text) {
    return std::any_of(q.begin(), q.end(), [&](const auto& c) { return c.utterance == text; });
}
// A bedroom: bed against the north wall facing -y (viewer facing it looks +y, right = +x), a
// nightstand each side, a lamp on the left one, a door in the south wall, three chairs.
std::vector<QueryObject> bedroom() {
    std::vector<QueryObject> o = {
        obj(0, "bed", {2, 3, 0.3f}, {1.4f, 2, 0.6f}, 0, "white"),
        obj(1, "nightstand", {0.9f, 3.8f, 0.25f}, {0.4f, 0.4f, 0.5f}, 0, "brown"),
        obj(2, "nightstand", {3.1f, 3.8f, 0.25f}, {0.4f, 0.4f, 0.5f}, 0, "blue"),
        obj(3, "lamp", {0.9f, 3.8f, 0.7f}, {0.2f, 0.2f, 0.4f}),
        obj(4, "door", {0.5f, 0.03f, 1}, {0.9f, 0.05f, 2}, 2),
        obj(5, "chair", {1.0f, 1.0f, 0.4f}, {0.5f, 0.5f, 0.8f}, 0, "red"),
        obj(6, "chair", {3.0f, 0.9f, 0.4f}, {0.5f, 0.5f, 0.8f}, 0, "red"),
        obj(7, "chair", {3.6f, 2.0f, 0.5f}, {0.6f, 0.6f, 1.0f}, 0, "green"),
    };
    o[3].support = 1;
    return o;
}
} // namespace

TEST_CASE("relations pick the geometric answer", "[synth][queries]") {
    const auto q = all_query_candidates(bedroom());
    CHECK(has(q, "facing the bed, the nightstand on the left", 1));
    CHECK(has(q, "facing the bed, the nightstand on the right", 2));
    CHECK(has(q, "the blue nightstand", 2));
    CHECK(has(q, "the green chair", 7));
    CHECK(has(q, "the lamp on the nightstand", 3) == false); // one lamp: unique, no relation needed
    CHECK(has(q, "the lamp", 3));
    CHECK(has(q, "the chair closest to the door", 5));
    CHECK(has(q, "the bed between the two nightstands", 0));
    CHECK(has(q, "the largest chair", 7));
    CHECK(has(q, "the tallest chair", 7));
}

TEST_CASE("ambiguous relations are dropped", "[synth][queries]") {
    auto o = bedroom();
    // Two red chairs: colour does not single either out.
    auto q = all_query_candidates(o);
    CHECK_FALSE(has_text(q, "the red chair"));
    // Chairs 5 and 6 nearly equidistant from the lamp-free nightstand side: move 6 so both are ~equally
    // close to the door; the closest must then be dropped (25% margin).
    o[5].box.center = {0.5f, 1.2f, 0.4f};
    o[6].box.center = {1.4f, 1.1f, 0.4f};
    q = all_query_candidates(o);
    CHECK_FALSE(has_text(q, "the chair closest to the door"));
    // Same size chairs: no largest / smallest among equals.
    o[7].box.size = o[5].box.size;
    q = all_query_candidates(o);
    CHECK_FALSE(has_text(q, "the largest chair"));
    CHECK_FALSE(has_text(q, "the smallest chair"));
    // Two lamps on the two nightstands: "on the nightstand" would fit both.
    o.push_back(obj(8, "lamp", {3.1f, 3.8f, 0.7f}, {0.2f, 0.2f, 0.4f}));
    o.back().support = 2;
    q = all_query_candidates(o);
    CHECK_FALSE(has_text(q, "the lamp on the nightstand"));
    CHECK(has(q, "facing the bed, the lamp on the left", 3));
}

TEST_CASE("every generated query is unambiguous under its own check and well-formed", "[synth][queries]") {
    Rng rng(11);
    const auto lines = generate_queries("s1", bedroom(), 30, rng);
    REQUIRE(!lines.empty());
    for (const auto& j : lines) {
        CHECK(j["dataset"] == "synth");
        CHECK(j["scene_id"] == "s1");
        CHECK(j["gt_box"].size() == 6);
        CHECK(j["view_dep"].get<bool>() == view_dependent(j["utterance"].get<std::string>()));
    }
    CHECK(view_dependent("facing the bed, the nightstand on the left"));
    CHECK_FALSE(view_dependent("the chair closest to the door"));
    CHECK(plural("bookshelf") == "bookshelves");
    CHECK(plural("bench") == "benches");
}

TEST_CASE("front and behind from a stated viewpoint", "[synth][queries]") {
    // The door is in the south wall facing +y: a viewer facing it looks -y, so "behind the table"
    // is the chair south of it (farther from the viewer), "in front of" the one north of it.
    const std::vector<QueryObject> o = {
        obj(0, "door", {2, 0.03f, 1}, {0.9f, 0.05f, 2}, 2),
        obj(1, "table", {2, 2.5f, 0.37f}, {1.2f, 0.8f, 0.74f}),
        obj(2, "chair", {2, 1.6f, 0.4f}, {0.5f, 0.5f, 0.8f}),
        obj(3, "chair", {2, 3.4f, 0.4f}, {0.5f, 0.5f, 0.8f}),
        obj(4, "chair", {0.5f, 2.5f, 0.4f}, {0.5f, 0.5f, 0.8f}),
    };
    const auto q = all_query_candidates(o);
    CHECK(has(q, "facing the door, the chair behind the table", 2));
    CHECK(has(q, "facing the door, the chair in front of the table", 3));
    // A second chair just beside the first makes "behind the table" ambiguous.
    auto crowded = o;
    crowded.push_back(obj(5, "chair", {2.45f, 1.6f, 0.4f}, {0.4f, 0.4f, 0.8f}));
    CHECK_FALSE(has_text(all_query_candidates(crowded), "facing the door, the chair behind the table"));
}
