// The RelationSpec rows: one per kind, each named once, each phrase in one row only (so the order of
// the rows never decides which kind a phrase means), and what the agent derives from them.
#include "agent/evidence.h"
#include "agent/scoring_params.h"
#include "language/query_parser.h"
#include "language/relation_spec.h"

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
        CHECK(p.weight(s.kind) == s.weight);
        CHECK(p.to_json()["weights"][s.name].get<float>() == s.weight);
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
