// ScanRefer-style multi-sentence descriptions: later sentences go on describing the target when their
// subject shares its head noun, and "to the left of it is a chair" makes the chair the subject.
#include "language/label_match.h"
#include "language/query_parser.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace sg;

namespace {
const std::vector<std::string> kLabels = {"office chair", "chair",  "desk", "table",
                                          "sink",         "toilet", "lamp", "bookshelf"};

const Relation* find_relation(const QueryStructure& q, RelationKind kind, const std::string& label) {
    for (const auto& r : q.relations)
        if (r.kind == kind)
            for (const auto& a : r.anchors)
                if (const auto m = match_labels(a, kLabels); !m.empty() && m.front() == label) return &r;
    return nullptr;
}
} // namespace

TEST_CASE("a later sentence about the target's head noun still describes the target", "[language][parser]") {
    const auto q = parse_query("the smooth office chair . the chair is next to the desk .", kLabels);
    CHECK(q.target.phrase == "office chair");
    CHECK(find_relation(q, RelationKind::Near, "desk"));
    const auto s = parse_query("the bathroom sink . the sink is next to the toilet .", kLabels);
    CHECK(find_relation(s, RelationKind::Near, "toilet"));
    // A sentence about another object does not.
    const auto t = parse_query("this is a lamp . the desk is next to the toilet .", kLabels);
    CHECK_FALSE(find_relation(t, RelationKind::Near, "toilet"));
}

TEST_CASE("an object named after 'to the left of it is' is the relation's subject", "[language][parser]") {
    const auto q = parse_query("this is a black chair . in front of it is a long wooden table .", kLabels);
    const Relation* r = find_relation(q, RelationKind::Front, "table");
    REQUIRE(r);
    CHECK(r->reversed);
}

TEST_CASE("'it is' followed by a place does not name the target", "[language][parser]") {
    const auto q =
        parse_query("the bookshelf is in the corner . it is beyond the table and chair .", kLabels);
    CHECK(q.target.phrase == "bookshelf");
    CHECK(parse_query("it is the brown lamp next to the bed", kLabels).target.phrase == "lamp");
}
