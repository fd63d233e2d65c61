// Real query forms (Nr3D / ScanRefer style) and what the rule parser must get out of them.
#include "language/label_match.h"
#include "language/query_parser.h"
#include "util/error.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>

using namespace sg;

namespace {
const std::vector<std::string> kLabels = {
    "chair", "door",   "nightstand", "bed",        "lamp",    "desk",      "table", "window",
    "couch", "pillow", "trash can",  "monitor",    "shelf",   "bookshelf", "box",   "towel",
    "sink",  "toilet", "cabinet",    "whiteboard", "picture", "curtain"};

std::string label_of(const std::string& phrase) {
    const auto m = match_labels(phrase, kLabels);
    return m.empty() ? std::string("(none)") : m.front();
}

bool has_relation(const QueryStructure& q, RelationKind kind, const std::string& anchor_label = "") {
    return std::any_of(q.relations.begin(), q.relations.end(), [&](const Relation& r) {
        if (r.kind != kind) return false;
        if (anchor_label.empty()) return r.anchors.empty();
        return std::any_of(r.anchors.begin(), r.anchors.end(),
                           [&](const std::string& a) { return label_of(a) == anchor_label; });
    });
}

struct Case {
    const char* utterance;
    const char* target;               // best label of the target phrase
    std::optional<RelationKind> kind; // none: the utterance relates nothing to the target
    const char* anchor;               // best label of the relation's anchor; "" for a unary relation
    const char* facing;               // best label of the viewpoint's faced object, "" for none
};
} // namespace

TEST_CASE("parser: target, relation and anchor of real query forms", "[language][parser]") {
    using K = RelationKind;
    const Case cases[] = {
        {"the chair closest to the door", "chair", K::Closest, "door", ""},
        {"facing the bed, the nightstand on the left", "nightstand", K::Left, "", "bed"},
        {"it is the lamp that is on the desk", "lamp", K::On, "desk", ""},
        {"the chair farthest from the windows", "chair", K::Farthest, "window", ""},
        {"next to the bed is the nightstand", "nightstand", K::Near, "bed", ""},
        {"the closest chair to the door", "chair", K::Closest, "door", ""},
        {"the door in between the two grey trash bins", "door", K::Between, "trash can", ""},
        {"the trash can under the desk", "trash can", K::Under, "desk", ""},
        {"the picture above the couch", "picture", K::Above, "couch", ""},
        {"the pillow behind the other pillows", "pillow", K::Behind, "", ""},
        {"when looking at the whiteboard choose the chair on the right", "chair", K::Right, "", "whiteboard"},
        {"the table to the right of the couch", "table", K::Right, "couch", ""},
        {"the largest table in the room", "table", K::Largest, "", ""},
        {"the smallest box", "box", K::Smallest, "", ""},
        {"the chair in the corner of the room", "chair", K::Corner, "", ""},
        {"the table in the middle of the room", "table", K::RoomCenter, "", ""},
        {"the towels closet to the sink", "towel", K::Closest, "sink", ""},
        // The shirt is on the chair: the chair is the shirt's anchor, which says nothing of where it is.
        {"there is a shirt thrown on top of this chair", "chair", std::nullopt, "", ""},
        {"this is a black chair . it is next to the desk .", "chair", K::Near, "desk", ""},
        {"the monitor on the top of the tall desk", "monitor", K::On, "desk", ""},
        {"facing the couches it is the couch on the left", "couch", K::Left, "", "couch"},
        {"the door with a poster on it", "door", K::On, "picture", ""},
        {"the cabinet against the wall", "cabinet", K::NearWall, "", ""},
    };
    for (const auto& c : cases) {
        INFO(c.utterance);
        const QueryStructure q = parse_query(c.utterance, kLabels);
        CHECK(label_of(q.target.phrase) == c.target);
        if (c.kind)
            CHECK(has_relation(q, *c.kind, c.anchor));
        else
            CHECK(q.relations.empty());
        CHECK(label_of(q.viewpoint.facing) == (*c.facing ? c.facing : "(none)"));
    }
}

TEST_CASE("parser: ordinals, negation, reversal and viewpoints", "[language][parser]") {
    SECTION("second from the left") {
        const auto q =
            parse_query("along the wall with five shelves it is the second from the right", kLabels);
        CHECK(label_of(q.target.phrase) == "shelf");
        auto it = std::find_if(q.relations.begin(), q.relations.end(),
                               [](const Relation& r) { return r.kind == RelationKind::Right; });
        REQUIRE(it != q.relations.end());
        CHECK(it->ordinal == 2);
    }
    SECTION("not the one by the door") {
        const auto q = parse_query("the chair not the one by the door", kLabels);
        REQUIRE(q.relations.size() == 1);
        CHECK(q.relations[0].kind == RelationKind::Near);
        CHECK(q.relations[0].negated);
    }
    SECTION("with a desk to its right") {
        const auto q = parse_query("its the door with a wood desk to its right", kLabels);
        CHECK(label_of(q.target.phrase) == "door");
        CHECK(std::any_of(q.relations.begin(), q.relations.end(),
                          [](const Relation& r) { return r.kind == RelationKind::Right && r.reversed; }));
    }
    SECTION("with your back to the door") {
        const auto q = parse_query("with your back to the door the lamp on the left", kLabels);
        CHECK(label_of(q.target.phrase) == "lamp");
        CHECK(label_of(q.viewpoint.standing_at) == "door");
    }
    SECTION("standing on the rug facing the doors") {
        const auto q = parse_query(
            "when standing at the bed facing the doors the correct one is second from the left", kLabels);
        CHECK(label_of(q.target.phrase) == "door");
        CHECK(label_of(q.viewpoint.facing) == "door");
        CHECK(label_of(q.viewpoint.standing_at) == "bed");
    }
    SECTION("the chair facing the window is a relation, not a viewpoint") {
        const auto q = parse_query("the chair facing the window", kLabels);
        CHECK(q.viewpoint.empty());
        CHECK(has_relation(q, RelationKind::Facing, "window"));
    }
    SECTION("the pillow on the left bed: left picks the bed") {
        const auto q = parse_query("the pillow on the left bed", kLabels);
        CHECK(label_of(q.target.phrase) == "pillow");
        REQUIRE(has_relation(q, RelationKind::On, "bed"));
        const auto on = std::find_if(q.relations.begin(), q.relations.end(),
                                     [](const Relation& r) { return r.kind == RelationKind::On; });
        CHECK(on->anchor_selectors == std::vector<RelationKind>{RelationKind::Left});
    }
}

TEST_CASE("parser: joined words only where a name is joined", "[language][parser]") {
    const std::vector<std::string> labels = {"cart", "carton", "nightstand", "trash can"};
    CHECK(parse_query("dark tall cart on the far right", labels).target.phrase == "cart");
    CHECK(parse_query("the night stand by the bed", labels).target.phrase == "night stand");
    CHECK(parse_query("the trashcan", labels).target.phrase == "trashcan");
}

TEST_CASE("parser: degenerate input never throws", "[language][parser]") {
    CHECK(parse_query("", kLabels).target.phrase.empty());
    CHECK(parse_query("...", kLabels).relations.empty());
    CHECK(parse_query("the thingamajig over there", kLabels).target.phrase.empty());
    CHECK_NOTHROW(parse_query("left left right of of between and", kLabels));
    CHECK_NOTHROW(parse_query("the chair", {}));
}

TEST_CASE("query structure round-trips through JSON", "[language][parser]") {
    const auto q =
        parse_query("facing the bed, the second lamp from the left that is not on the desk", kLabels);
    const auto back = QueryStructure::from_json(q.to_json());
    CHECK(back.to_json() == q.to_json());
    CHECK_THROWS_AS(QueryStructure::from_json(nlohmann::json("garbage")), Error);
    // A kind no row names is an error, not "near".
    auto j = q.to_json();
    j["relations"][0]["kind"] = "along_the_ceiling";
    CHECK_THROWS_WITH(QueryStructure::from_json(j), Catch::Contains("along_the_ceiling"));
    CHECK(QueryStructure::from_json(nlohmann::json::object()).to_json() == QueryStructure{}.to_json());
}

TEST_CASE("parser: a side word that places another object is reversed onto it", "[language][parser]") {
    const auto reversed_side = [](const std::string& utterance, RelationKind kind,
                                  const std::string& anchor) {
        const auto q = parse_query(utterance, kLabels);
        return std::any_of(q.relations.begin(), q.relations.end(), [&](const Relation& r) {
            return r.kind == kind && r.reversed && r.anchors.size() == 1 && label_of(r.anchors[0]) == anchor;
        });
    };
    // Real ScanRefer forms: the sentence opens with the side, or "it 's" is split by the tokenizer.
    CHECK(reversed_side(
        "this is a tall lamp with a shade on top . to the right is a couch with a laptop on it .",
        RelationKind::Right, "couch"));
    CHECK(
        reversed_side("the bookshelf is the length of the room . there is another bookshelf to it 's left .",
                      RelationKind::Left, "bookshelf"));
    CHECK(
        reversed_side("there is a rectangular monitor . it is on a desk with another monitor on the right .",
                      RelationKind::Right, "monitor"));
    // The target's own side stays a pick.
    const auto q = parse_query("the chair on the left is next to the table", kLabels);
    CHECK(std::any_of(q.relations.begin(), q.relations.end(),
                      [](const Relation& r) { return r.kind == RelationKind::Left && r.anchors.empty(); }));
}

TEST_CASE("parser: it is facing the table is the target's relation, not a viewpoint", "[language][parser]") {
    for (const char* u : {"this is a blue chair . it is facing a table .",
                          "a black chair that faces the desk", "this is a chair . it 's facing the bed ."}) {
        INFO(u);
        const auto q = parse_query(u, kLabels);
        CHECK(q.viewpoint.empty());
        CHECK(label_of(q.target.phrase) == "chair");
        CHECK(std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
            return r.kind == RelationKind::Facing && !r.anchors.empty();
        }));
    }
    // The speaker's viewpoint still opens a sentence.
    CHECK(label_of(parse_query("facing the bed , the lamp on the left", kLabels).viewpoint.facing) == "bed");
}

TEST_CASE("parser: closest to a thing no label names asks for an anchor, not the viewer",
          "[language][parser]") {
    const auto q = parse_query("i am the chair closest to the mushroom on the wall", kLabels);
    CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Front; }));
    const auto you = parse_query("choose the table closest to you", kLabels);
    CHECK(std::any_of(you.relations.begin(), you.relations.end(),
                      [](const Relation& r) { return r.kind == RelationKind::Front && r.anchors.empty(); }));
}

TEST_CASE("parser: a later this-phrase names the target again and does not replace it",
          "[language][parser]") {
    const auto q =
        parse_query("this desk is lying parallel to the bed . a chair is in front of this table .", kLabels);
    CHECK(label_of(q.target.phrase) == "desk");
    // Mid-sentence, with no earlier this-phrase, it still names the target.
    CHECK(label_of(parse_query("there is a shirt thrown on top of this chair", kLabels).target.phrase) ==
          "chair");
}

TEST_CASE("parser: with a thing on top puts that thing on the target", "[language][parser]") {
    const auto q = parse_query("this is a white cabinet . it has a lamp on top .", kLabels);
    CHECK(label_of(q.target.phrase) == "cabinet");
    CHECK(std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
        return r.kind == RelationKind::On && r.reversed && r.anchors.size() == 1 &&
               label_of(r.anchors[0]) == "lamp";
    }));
    CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Highest; }));
}

TEST_CASE("parser: at the end of the table is near one end of it", "[language][parser]") {
    const auto at_end = [](const std::string& u) {
        const auto q = parse_query(u, kLabels);
        return std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
            return r.kind == RelationKind::Near && r.at_end && r.anchors.size() == 1 &&
                   label_of(r.anchors[0]) == "table";
        });
    };
    CHECK(at_end("this is a chair . it is at the end of the table ."));
    CHECK(at_end("the chair at the head of the table"));
    // A bare "at the end" is the end of the object named before, here or in an earlier sentence.
    CHECK(at_end("this is a chair . it is at the table . it is on the end"));
    CHECK(at_end("the chair at the table at the end"));
    CHECK_FALSE(at_end("the chair next to the table"));
    const auto q = parse_query("the chair at the end of the table", kLabels);
    CHECK(QueryStructure::from_json(q.to_json()).to_json() == q.to_json());
}

TEST_CASE("parser: between two others is between objects of the target's kind", "[language][parser]") {
    for (const char* u : {"the chair is between two others", "the door between the other two",
                          "it is the chair in the middle of two others"}) {
        INFO(u);
        const auto q = parse_query(u, kLabels);
        const std::string kind = label_of(q.target.phrase);
        CHECK(std::any_of(q.relations.begin(), q.relations.end(), [&](const Relation& r) {
            return r.kind == RelationKind::Between && r.anchors.size() == 1 && label_of(r.anchors[0]) == kind;
        }));
    }
    // Other things are not others of its kind.
    const auto q = parse_query("a white monitor on the floor between many other things", kLabels);
    CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Between; }));
}

TEST_CASE("parser: colours joined by and stay with their object", "[language][parser]") {
    CHECK(has_relation(parse_query("the chair next to a blue and black box", kLabels), RelationKind::Near,
                       "box"));
    // A real clause break still stops the anchor search.
    CHECK_FALSE(has_relation(parse_query("the chair next to it and the box is blue", kLabels),
                             RelationKind::Near, "box"));
}

TEST_CASE("parser: the corner of a table is at the table, not a room corner", "[language][parser]") {
    const auto q = parse_query("this is a monitor on the corner of the desk", kLabels);
    CHECK(std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
        return r.kind == RelationKind::Near && r.at_corner && r.anchors.size() == 1 &&
               label_of(r.anchors[0]) == "desk";
    }));
    CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Corner; }));
    CHECK(QueryStructure::from_json(q.to_json()).to_json() == q.to_json());
    // The room's corner is still one.
    CHECK(has_relation(parse_query("the chair in the corner of the room", kLabels), RelationKind::Corner));
}

TEST_CASE("parser: the upper left corner is the far one, not the highest", "[language][parser]") {
    const auto q = parse_query("facing the door the box in the upper left corner", kLabels);
    const auto corner = std::find_if(q.relations.begin(), q.relations.end(),
                                     [](const Relation& r) { return r.kind == RelationKind::Corner; });
    REQUIRE(corner != q.relations.end());
    CHECK(std::count(corner->anchor_selectors.begin(), corner->anchor_selectors.end(),
                     RelationKind::Behind) == 1);
    CHECK(std::count(corner->anchor_selectors.begin(), corner->anchor_selectors.end(), RelationKind::Left) ==
          1);
    CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Highest; }));
}

TEST_CASE("parser: the farthest corner is the far one and farthest towards a thing is nearest it",
          "[language][parser]") {
    const auto corners = [](const std::string& u) {
        std::vector<Relation> out;
        for (const auto& r : parse_query(u, kLabels).relations)
            if (r.kind == RelationKind::Corner) out.push_back(r);
        return out;
    };
    const auto far_corner = corners("the towel in the farthest corner of the room");
    REQUIRE(far_corner.size() == 1);
    CHECK_FALSE(far_corner[0].negated);
    CHECK(far_corner[0].anchor_selectors == std::vector<RelationKind>{RelationKind::Behind});
    const auto towards = corners("the chair farthest towards the corner of the room");
    REQUIRE(towards.size() == 1);
    CHECK_FALSE(towards[0].negated);
    // One corner relation, the negated one: the corner word is its anchor, not a second relation.
    const auto away = corners("the chair farthest from the corner");
    REQUIRE(away.size() == 1);
    CHECK(away[0].negated);
    const auto not_in = corners("the chair that is not in the corner");
    REQUIRE(not_in.size() == 1);
    CHECK(not_in[0].negated);
    CHECK(has_relation(parse_query("the darker pillow farthest to the foot of the bed", kLabels),
                       RelationKind::Closest, "bed"));
    CHECK(has_relation(parse_query("the pillow farthest from the bed", kLabels), RelationKind::Farthest,
                       "bed"));
}

TEST_CASE("parser: next to the door and the dresser is near both", "[language][parser]") {
    const auto q = parse_query("the trash can next to the door and desk", kLabels);
    CHECK(has_relation(q, RelationKind::Near, "door"));
    CHECK(has_relation(q, RelationKind::Near, "desk"));
    const auto closest = parse_query("the small shelf closest to the window and the whiteboard", kLabels);
    CHECK(has_relation(closest, RelationKind::Closest, "window"));
    CHECK(has_relation(closest, RelationKind::Closest, "whiteboard"));
    // A new clause or a counted second object is not a second anchor.
    CHECK_FALSE(has_relation(parse_query("the chair next to the table and the lamp is on", kLabels),
                             RelationKind::Near, "lamp"));
    CHECK_FALSE(has_relation(parse_query("the table with five chairs and no lamp", kLabels),
                             RelationKind::Near, "lamp"));
}

TEST_CASE("parser: looking in from the door stands at the door", "[language][parser]") {
    for (const char* u : {"looking in from the door the table on the right",
                          "if looking from the door the front left chair"}) {
        INFO(u);
        const auto q = parse_query(u, kLabels);
        CHECK(label_of(q.viewpoint.standing_at) == "door");
        CHECK(label_of(q.target.phrase) != "door");
    }
}

TEST_CASE("parser: a faced thing the scene lacks does not take the next object", "[language][parser]") {
    const auto q = parse_query("facing the mural the third chair from the left", kLabels);
    CHECK(label_of(q.target.phrase) == "chair");
    CHECK(q.viewpoint.facing.empty());
    // "the foot of the bed" is still one phrase.
    CHECK(
        label_of(parse_query("facing the foot of the bed the door on the left", kLabels).viewpoint.facing) ==
        "bed");
}

TEST_CASE("parser: what a faced or passed object has on it is not the target's", "[language][parser]") {
    const auto faced =
        parse_query("the monitor on the right when facing the table with monitors on it", kLabels);
    CHECK(label_of(faced.viewpoint.facing) == "table");
    CHECK(std::none_of(faced.relations.begin(), faced.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::On; }));
    const auto passed = parse_query("the couch in front of the table with magazines on it", kLabels);
    CHECK(has_relation(passed, RelationKind::Front, "table"));
    CHECK(std::none_of(passed.relations.begin(), passed.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::On; }));
    // The target's own "with ... on it" still reverses.
    const auto own = parse_query("the table with a lamp on it", kLabels);
    CHECK(std::any_of(own.relations.begin(), own.relations.end(),
                      [](const Relation& r) { return r.kind == RelationKind::On && r.reversed; }));
}

TEST_CASE("parser: the bathroom door is a door by the bathroom's fixtures", "[language][parser]") {
    for (const char* u : {"the bathroom door not the other doors", "the door that leads to the bathroom",
                          "the door to the bathroom"}) {
        INFO(u);
        const auto q = parse_query(u, kLabels);
        CHECK(label_of(q.target.phrase) == "door");
        CHECK(std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
            return r.kind == RelationKind::Near && r.within_m > 0.0f &&
                   std::find(r.anchors.begin(), r.anchors.end(), "toilet") != r.anchors.end();
        }));
    }
    const auto plain = parse_query("the door next to the sink", kLabels);
    CHECK(std::none_of(plain.relations.begin(), plain.relations.end(),
                       [](const Relation& r) { return r.within_m > 0.0f; }));
}

TEST_CASE("parser: a room corner's side words are the corner's alone", "[language][parser]") {
    const auto q = parse_query("facing the door the box in the upper right corner", kLabels);
    CHECK(std::none_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
        return r.kind == RelationKind::Right || r.kind == RelationKind::Highest;
    }));
    // An object's corner keeps them: "the left corner of the desk" is on the desk's left.
    CHECK(has_relation(parse_query("the chair at the left corner of the desk", kLabels), RelationKind::Left));
    // "overhead" is up.
    CHECK(has_relation(parse_query("the overhead cabinet closest to the sink", kLabels),
                       RelationKind::Highest));
}

TEST_CASE("parser: one before a noun is a number and not the target", "[language][parser]") {
    const auto q = parse_query("the table with only one chair", kLabels);
    CHECK(label_of(q.target.phrase) == "table");
    CHECK(std::any_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
        return r.kind == RelationKind::Near && r.count == 1 && r.anchors.size() == 1 &&
               label_of(r.anchors[0]) == "chair";
    }));
    // Alone, it still stands for the target's kind.
    const auto alone = parse_query("the chair is the one by the door", kLabels);
    CHECK(label_of(alone.target.phrase) == "chair");
    CHECK(has_relation(alone, RelationKind::Near, "door"));
}

TEST_CASE("parser: the furthest to the right is the rightmost and not also the farthest away",
          "[language][parser]") {
    const auto q = parse_query("this is the chair furthest to the right", kLabels);
    CHECK(has_relation(q, RelationKind::Right));
    CHECK(std::none_of(q.relations.begin(), q.relations.end(), [](const Relation& r) {
        return r.kind == RelationKind::Behind || r.kind == RelationKind::Farthest;
    }));
    CHECK(has_relation(parse_query("the chair furthest from the door", kLabels), RelationKind::Farthest,
                       "door"));
    const auto named = parse_query("it is the furthest box to the right", kLabels);
    CHECK(has_relation(named, RelationKind::Right));
    CHECK(std::none_of(named.relations.begin(), named.relations.end(),
                       [](const Relation& r) { return r.kind == RelationKind::Behind; }));
    // A side word further on belongs to something else: "the farthest box under the left desk".
    CHECK(has_relation(parse_query("the farthest box under the left desk", kLabels), RelationKind::Behind));
}

TEST_CASE("parser: a definite description with a modifier presupposes several of its kind",
          "[language][parser]") {
    CHECK(parse_query("the table between the two chairs", kLabels).target.restrictive);
    CHECK(parse_query("it is the small brown table closest to the door", kLabels).target.restrictive);
    CHECK(parse_query("choose the chair that is by the window", kLabels).target.restrictive);
    // Describing the one object named, not telling it from others of its kind:
    CHECK_FALSE(parse_query("the table is brown . it is near the door", kLabels).target.restrictive);
    CHECK_FALSE(parse_query("there is a table closest to the door", kLabels).target.restrictive);
    CHECK_FALSE(parse_query("a brown table .", kLabels).target.restrictive);
    CHECK_FALSE(parse_query("the table", kLabels).target.restrictive);
    // It survives the round trip the engine hands back to the agent.
    const auto q = parse_query("the chair next to the bed", kLabels);
    CHECK(QueryStructure::from_json(q.to_json()).target.restrictive);
}

TEST_CASE("parser: fixed to and covering and diagonal to are near and the viewer is the viewer",
          "[language][parser]") {
    CHECK(has_relation(parse_query("the shelf is attached to the wall", kLabels), RelationKind::NearWall));
    CHECK(has_relation(parse_query("it is a curtain . it covers the window", kLabels), RelationKind::Near,
                       "window"));
    CHECK(has_relation(parse_query("the chair diagonal to the table", kLabels), RelationKind::Near, "table"));
    CHECK(has_relation(parse_query("this chair is closest to the viewer", kLabels), RelationKind::Front));
}

TEST_CASE("parser: between an object and the wall is by the object and against the wall",
          "[language][parser]") {
    for (const char* u :
         {"the chair is between the cabinet and the wall", "the chair is between the wall and the cabinet"}) {
        const auto q = parse_query(u, kLabels);
        CHECK(has_relation(q, RelationKind::Near, "cabinet"));
        CHECK(has_relation(q, RelationKind::NearWall));
        CHECK(std::none_of(q.relations.begin(), q.relations.end(),
                           [](const Relation& r) { return r.kind == RelationKind::Between; }));
    }
    CHECK(has_relation(parse_query("the chair is between the desk and the bed", kLabels),
                       RelationKind::Between, "bed"));
}

TEST_CASE("parser: the closest one to the door is closest to the door and not to its own kind",
          "[language][parser]") {
    const auto q = parse_query("the chair is the closest one to the door", kLabels);
    CHECK(has_relation(q, RelationKind::Closest, "door"));
    CHECK_FALSE(has_relation(q, RelationKind::Closest, "chair"));
    CHECK(has_relation(parse_query("it is the second farthest one from the window", kLabels),
                       RelationKind::Farthest, "window"));
    // After another relation, "one" is another of the target's kind: "the lamp above the white one".
    CHECK(has_relation(parse_query("the lamp above the white one", kLabels), RelationKind::Above, "lamp"));
}

TEST_CASE("parser: behind and to the left of the couch puts both relations on the couch",
          "[language][parser]") {
    const auto q = parse_query("the bookshelf is behind and to the left of the couch", kLabels);
    CHECK(has_relation(q, RelationKind::Behind, "couch"));
    CHECK(has_relation(q, RelationKind::Left, "couch"));
    const auto partly = parse_query("the picture is above , and partially to the right of the bed", kLabels);
    CHECK(has_relation(partly, RelationKind::Above, "bed"));
    CHECK(has_relation(partly, RelationKind::Right, "bed"));
}

TEST_CASE("parser: at the front left of the table puts both relations on the table", "[language][parser]") {
    const auto q = parse_query("the chair is at the front left of the table", kLabels);
    CHECK(has_relation(q, RelationKind::Front, "table"));
    CHECK(has_relation(q, RelationKind::Left, "table"));
    CHECK(has_relation(parse_query("the chair at the back - right of the desk", kLabels),
                       RelationKind::Behind, "desk"));
    // Of the room, both stay places in the room.
    const auto room = parse_query("the chair is in the back right of the room", kLabels);
    CHECK(has_relation(room, RelationKind::Behind));
    CHECK(has_relation(room, RelationKind::Right));
}

TEST_CASE("parser: with its back to the wall is against the wall", "[language][parser]") {
    CHECK(has_relation(parse_query("a chair sits with it 's back to the wall .", kLabels),
                       RelationKind::NearWall));
    CHECK(
        has_relation(parse_query("the chair . its back is to the wall .", kLabels), RelationKind::NearWall));
    CHECK(has_relation(parse_query("the chair with its back to the desk", kLabels), RelationKind::Near,
                       "desk"));
    // The viewer's back is the viewpoint, not a relation of the chair.
    const auto viewer = parse_query("with your back to the door , the chair on the left", kLabels);
    CHECK_FALSE(has_relation(viewer, RelationKind::Near, "door"));
    CHECK(has_relation(viewer, RelationKind::Left));
}

TEST_CASE("parser: placed on the side of the wall is against the wall", "[language][parser]") {
    CHECK(has_relation(parse_query("there is a chair . placed on the side of the wall .", kLabels),
                       RelationKind::NearWall));
    CHECK(has_relation(parse_query("the chair is on the side of the table", kLabels), RelationKind::Near,
                       "table"));
}

TEST_CASE("parser: the last noun of a compound is its head", "[language][parser]") {
    // "the nightstand lamp" is a lamp, "the bed pillow" a pillow: the first noun only says which one.
    for (const auto& [u, head] : std::vector<std::pair<const char*, const char*>>{
             {"this is a nightstand lamp . it is on the nightstand", "lamp"},
             {"the object is a bed pillow on the bed", "pillow"},
             {"the kitchen table chair is under the table", "chair"},
             {"a small towel shelf next to the sink", "shelf"}}) {
        INFO(u);
        const auto q = parse_query(u, kLabels);
        CHECK(label_of(q.target.phrase) == head);
        CHECK(q.target_reason.find("the last noun of") != std::string::npos);
    }
    // The annotators' "box" / "object" for the marked box and an object's door are no heads.
    CHECK(label_of(parse_query("the pillow box that is by itself", kLabels).target.phrase) == "pillow");
    CHECK(label_of(parse_query("the grey monitor object on the desk", kLabels).target.phrase) == "monitor");
    CHECK(label_of(parse_query("the cabinet door is open", kLabels).target.phrase) == "cabinet");
    // Words apart are two mentions still, and the compound is only the target's: an anchor's words stay
    // as they were.
    CHECK(label_of(parse_query("the desk , lamp on it", kLabels).target.phrase) == "desk");
    const auto anchored = parse_query("the chair next to the nightstand lamp", kLabels);
    CHECK(label_of(anchored.target.phrase) == "chair");
    CHECK(has_relation(anchored, RelationKind::Near, "nightstand"));
}

TEST_CASE("parser: a plural noun is no compound's modifier", "[language][parser]") {
    // "the kitchen cabinets sink and counter" lists three things; its first is the target.
    const auto listed = parse_query("the cabinets sink and counter", kLabels);
    CHECK(label_of(listed.target.phrase) == "cabinet");
    CHECK(listed.target_reason.find("the last noun of") == std::string::npos);
    // A noun that has only a plural modifies as it is: "the clothes basket" is a basket.
    const auto clothes = parse_query("the clothes basket by the door", kLabels);
    CHECK(clothes.target.phrase == "basket");
    CHECK(clothes.target_reason.find("the last noun of 'clothes basket'") != std::string::npos);
    // and a singular modifier still does.
    CHECK(label_of(parse_query("the cabinet sink and counter", kLabels).target.phrase) == "sink");
}

TEST_CASE("parser: an object named but bound by no relation word is a weak near", "[language][parser]") {
    const auto weak_near = [](const char* utterance, const char* anchor_label) {
        const auto q = parse_query(utterance, kLabels);
        return q.relations.size() == 1 && has_relation(q, RelationKind::Near, anchor_label) &&
               q.relations.front().strength < 1.0f;
    };
    CHECK(weak_near("the cabinet holds the sink", "sink"));
    CHECK(weak_near("the couch where the lamp is", "lamp"));
    CHECK(label_of(parse_query("the cabinet holds the sink", kLabels).target.phrase) == "cabinet");
    // A source ("pulled out from its desk"), a negated object and the target's own kind are not by it.
    CHECK(parse_query("this chair is pulled out from its desk", kLabels).relations.empty());
    CHECK(parse_query("choose the round chair do not choose the couch", kLabels).relations.empty());
    CHECK(parse_query("the chair that looks like the other chairs", kLabels).relations.empty());
    // Only in the target's sentence, and only when no relation word bound anything.
    CHECK(parse_query("this is a chair . a bed is white", kLabels).relations.empty());
    CHECK(parse_query("the chair left of the desk where the lamp is", kLabels).relations.size() == 1);
    CHECK(parse_query("the chair next to it and the box is blue", kLabels).relations.empty());
    // Another name of the target itself.
    CHECK(parse_query("the object is a fully closed door", {"object", "door"}).relations.empty());
    CHECK(parse_query("this is the massive lamp type shelf", kLabels).relations.empty());
}
