// The RelationSpec rows: one per kind, each named once, each phrase in one row only (so the order of
// the rows never decides which kind a phrase means), and what the agent derives from them.
#include "agent/evidence.h"
#include "agent/relation_scorers.h"
#include "agent/scoring_params.h"
#include "agent/viewer.h"
#include "language/query_parser.h"
#include "language/relation_spec.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace sg;

TEST_CASE("relation specs: one row per kind, names unique and round-tripping", "[language][spec]") {
    const auto specs = relation_specs();
    REQUIRE(specs.size() == kRelationKindCount);
    std::set<std::string> names;
    for (size_t i = 0; i < specs.size(); ++i) {
        const RelationSpec& s = specs[i];
        INFO(s.name);
        CHECK(size_t(s.kind) == i);
        CHECK(names.insert(s.name).second);
        CHECK(relation_kind_from_string(s.name) == s.kind);
        CHECK(to_string(s.kind) == s.name);
        nlohmann::json j = s.kind;
        CHECK(j.get<RelationKind>() == s.kind);
    }
    CHECK_FALSE(relation_kind_from_string("nowhere"));
}

TEST_CASE("relation specs: every phrase belongs to one kind", "[language][spec]") {
    std::set<std::string> seen;
    for (const RelationSpec& s : relation_specs())
        for (const RelationPhrase& p : s.phrases) {
            INFO(s.name << ": " << p.words);
            CHECK(seen.insert(p.words).second);
            CHECK(p.strength > 0.0f);
            CHECK(p.strength <= 1.0f);
        }
    CHECK(seen.size() > 200);
}

TEST_CASE("relation specs: weights and picks come from the rows", "[agent][spec]") {
    const ScoringParams p;
    for (const RelationSpec& s : relation_specs()) {
        INFO(s.name);
        const auto& scorer = relation_detail::relation_scorer(s.kind);
        CHECK(scorer.kind == s.kind);
        CHECK(p.weight(s.kind) == scorer.weight);
        CHECK(p.to_json()["weights"][s.name].get<float>() == scorer.weight);
        Relation bare;
        bare.kind = s.kind;
        Relation anchored = bare;
        anchored.anchors = {"table"};
        CHECK(is_pick(bare) == (s.pick != PickRule::Never));
        CHECK(is_pick(anchored) == (s.pick == PickRule::Always));
    }
}

TEST_CASE("relation specs: a phrase that negates its kind", "[language][spec]") {
    const auto q = parse_query("the shelf outside of the bathroom", {"shelf", "toilet", "door"});
    REQUIRE(q.relations.size() == 1);
    CHECK(q.relations[0].kind == RelationKind::Near);
    CHECK(q.relations[0].negated);
    const auto in = parse_query("the shelf in the bathroom", {"shelf", "toilet", "door"});
    REQUIRE(in.relations.size() == 1);
    CHECK_FALSE(in.relations[0].negated);
}

TEST_CASE("relation specs: along an object is its own kind, along a wall a place", "[language][spec]") {
    const auto q = parse_query("the chair along the table", {"chair", "table"});
    REQUIRE(q.relations.size() == 1);
    CHECK(q.relations[0].kind == RelationKind::Along);
    CHECK(q.relations[0].anchors == std::vector<std::string>{"table"});
    const auto w = parse_query("the shelf along the wall", {"shelf", "table"});
    REQUIRE(w.relations.size() == 1);
    CHECK(w.relations[0].kind == RelationKind::NearWall);
}

TEST_CASE("relation scorers: every row has the functions its measure calls", "[agent][spec]") {
    using relation_detail::AnchorMeasure;
    for (const auto& row : relation_detail::relation_scorers()) {
        INFO(to_string(row.kind));
        CHECK((row.with_anchor == AnchorMeasure::Fit) == (row.fit != nullptr));
        if (row.with_anchor == AnchorMeasure::None) CHECK(row.without_anchor != nullptr);
    }
}

TEST_CASE("relation scorers: each row's measures are the ones the agent uses", "[agent][spec]") {
    using relation_detail::AnchorMeasure;
    const Object table = test::box_object(1, "table", {0.0f, 0.0f, 0.4f}, {1.6f, 0.8f, 0.8f});
    const Object near_cup = test::box_object(2, "cup", {0.2f, 0.1f, 0.85f}, {0.1f, 0.1f, 0.1f});
    const Object far_cup = test::box_object(3, "cup", {-2.0f, 2.0f, 0.05f}, {0.1f, 0.1f, 0.1f});
    const std::vector<const Object*> candidates{&near_cup, &far_cup}, anchors{&table}, none;
    Camera camera;
    camera.eye = {0.0f, -3.0f, 1.5f};
    camera.target = {0.0f, 0.0f, 0.5f};
    const ViewerFrame viewer = ViewerFrame::from_camera(camera, "test");
    const Box room{{0.0f, 0.0f, 1.5f}, {6.0f, 6.0f, 3.0f}};
    const ScoringParams params;
    for (const auto& row : relation_detail::relation_scorers()) {
        INFO(to_string(row.kind));
        Relation r;
        r.kind = row.kind;
        const auto bare = score_relation(r, RelationInput{candidates, none, viewer, room, params});
        CHECK(bare.empty() == (row.without_anchor == nullptr));
        r.anchors = {"table"};
        const auto anchored = score_relation(r, RelationInput{candidates, anchors, viewer, room, params});
        REQUIRE(anchored.size() == 2);
        // A kind that takes no anchor judges nobody by one; the others tell the two cups apart.
        if (row.with_anchor == AnchorMeasure::None || row.with_anchor == AnchorMeasure::Between)
            CHECK((anchored[0] == 0.0f && anchored[1] == 0.0f));
        else
            CHECK(anchored[0] != anchored[1]);
    }
}
