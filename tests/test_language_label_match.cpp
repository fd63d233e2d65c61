#include "language/label_match.h"

#include <catch2/catch.hpp>

using namespace sg;

namespace {
using Labels = std::vector<std::string>;

std::string best(const std::string& phrase, const Labels& labels) {
    const auto m = match_labels(phrase, labels);
    return m.empty() ? std::string("(none)") : m.front();
}
} // namespace

TEST_CASE("synonyms across ScanNet, ScanNet200 and raw category names", "[language][labels]") {
    const Labels scannet200 = {"couch",        "nightstand",   "trash can",    "monitor", "tv",
                               "dresser",      "bookshelf",    "office chair", "chair",   "table",
                               "coffee table", "refrigerator", "whiteboard"};
    const std::pair<const char*, const char*> cases[] = {
        {"sofa", "couch"},
        {"the couches", "couch"},
        {"night stand", "nightstand"},
        {"night table", "nightstand"},
        {"nightstands", "nightstand"},
        {"trash bin", "trash can"},
        {"garbage bin", "trash can"},
        {"wastebasket", "trash can"},
        {"trashcan", "trash can"},
        {"computer monitor", "monitor"},
        {"screen", "monitor"},
        {"television", "tv"},
        {"chest of drawers", "dresser"},
        {"drawers", "dresser"},
        {"book shelf", "bookshelf"},
        {"bookcase", "bookshelf"},
        {"computer chair", "office chair"},
        {"fridge", "refrigerator"},
        {"white board", "whiteboard"},
        {"coffee table", "coffee table"},
        {"chiar", "chair"},
    };
    for (const auto& [phrase, label] : cases) {
        INFO(phrase);
        CHECK(best(phrase, scannet200) == label);
    }
}

TEST_CASE("recycling bins are trash cans, and raw labels with plurals match", "[language][labels]") {
    CHECK(best("recycling bin", {"trash can"}) == "trash can");
    CHECK(best("trash can", {"recycling bin"}) == "recycling bin");
    CHECK(best("kitchen cabinet", {"kitchen cabinets"}) == "kitchen cabinets");
    CHECK(best("book", {"books"}) == "books");
}

TEST_CASE("hierarchy: a general word matches kinds of it, exact names first", "[language][labels]") {
    const Labels labels = {"armchair", "office chair", "chair", "lamp"};
    const auto m = score_labels("chair", labels);
    REQUIRE(m.size() == 3);
    CHECK(m[0].label == "chair");
    CHECK(m[0].score == Approx(1.0));
    CHECK(m[1].score < m[0].score);
    // A specific word still finds the general label when that is all the scene has.
    CHECK(best("office chair", {"chair", "table"}) == "chair");
    CHECK(best("armchair", {"chair", "couch"}) == "chair");
    // Tables: the general word covers its kinds.
    CHECK(match_labels("table", {"coffee table", "end table", "lamp"}).size() == 2);
}

TEST_CASE("matching is precise: no match is better than a wrong one", "[language][labels]") {
    CHECK(match_labels("lamp", {"chair", "table"}).empty());
    CHECK(match_labels("", {"chair"}).empty());
    CHECK(match_labels("chair", {}).empty());
    CHECK(best("table", {"tablet", "table"}) == "table");
    CHECK(match_labels("bed", {"bedroom door"}).empty());
    CHECK(match_labels("desk", {"desk lamp"}).empty()); // a desk lamp is a lamp
    CHECK(best("desk lamp", {"lamp", "desk"}) == "lamp");
}

TEST_CASE("no label names the phrase: its siblings or a label ending in it, never when one does",
          "[language][labels]") {
    // A detector calls every board "whiteboard": "the blackboard" means one of them, not any object.
    const auto boards = score_labels("the blackboard near the door", {"door", "whiteboard", "chair"});
    REQUIRE(boards.size() == 1);
    CHECK(boards[0].label == "whiteboard");
    CHECK(boards[0].score == Approx(kMinLabelScore));
    CHECK(match_labels("the can by the desk", {"desk", "trash can"}) ==
          std::vector<std::string>{"trash can"});
    // With the named label present the nearest ones stay out.
    CHECK(match_labels("the blackboard", {"blackboard", "whiteboard"}) ==
          std::vector<std::string>{"blackboard"});
    // Nothing near: still nothing (every object is then a candidate).
    CHECK(match_labels("the spaceship", {"whiteboard", "trash can"}).empty());
}

TEST_CASE("holders and cases are named by what they hold", "[language][labels]") {
    // ScanRefer's "tissue holder" is the raw category's toilet paper dispenser, its "guitar case" an
    // instrument case; the guitar itself stays a guitar.
    const Labels raw = {"toilet paper dispenser", "paper towel dispenser", "instrument case", "guitar",
                        "toilet"};
    CHECK(best("a double tissue holder", raw) == "toilet paper dispenser");
    CHECK(best("the toilet roll holder", raw) == "toilet paper dispenser");
    CHECK(best("the black guitar case", raw) == "instrument case");
    CHECK(best("a guitar bag", raw) == "instrument case");
    CHECK(best("the green guitar", raw) == "guitar");
}
