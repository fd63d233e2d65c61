#include "vlm/answer_parse.h"

#include <catch2/catch.hpp>

using namespace sg;
using Strings = std::vector<std::string>;

TEST_CASE("parse answers: plain and fenced JSON", "[vlm][answer]") {
    auto a = parse_target_anchor(R"({"Target": "chair", "Anchor": ["table", "window"]})");
    CHECK(a.target == "chair");
    CHECK(a.anchors == Strings{"table", "window"});
    CHECK(a.raw.is_object());

    a = parse_target_anchor(
        "Sure! Here you go:\n```json\n{\"Target\": \"lamp\", \"Anchor\": \"desk\"}\n```\nHope it helps.");
    CHECK(a.target == "lamp");
    CHECK(a.anchors == Strings{"desk"});
}

TEST_CASE("parse answers: model slips are repaired", "[vlm][answer]") {
    // Python quoting, an apostrophe inside a single-quoted string, a trailing comma.
    auto a = parse_target_anchor("{'Target': 'kid's bed', 'Anchor': ['door', 'rug',],}");
    CHECK(a.target == "kid's bed");
    CHECK(a.anchors == Strings{"door", "rug"});
    // Lower-case keys, None anchor, prose around it.
    a = parse_target_anchor("The answer is {target: 'trash can', anchor: None} as requested.");
    CHECK(a.target == "trash can");
    CHECK(a.anchors.empty());
    // A string anchor lists several objects.
    a = parse_target_anchor(R"({"Target": "pillow", "Anchor": "bed, nightstand"})");
    CHECK(a.anchors == Strings{"bed", "nightstand"});
    // Empty anchors in every spelling.
    for (const char* text : {R"({"Target": "sofa", "Anchor": []})", R"({"Target": "sofa", "Anchor": ""})",
                             R"({"Target": "sofa"})"}) {
        a = parse_target_anchor(text);
        CHECK(a.target == "sofa");
        CHECK(a.anchors.empty());
    }
    // Labelled lines instead of JSON.
    a = parse_target_anchor("**Target**: monitor\n**Anchor**: keyboard");
    CHECK(a.target == "monitor");
    CHECK(a.anchors == Strings{"keyboard"});
}

TEST_CASE("parse answers: the first usable object wins over decoys", "[vlm][answer]") {
    // A brace inside a string and an object without Target come first.
    const auto a = parse_target_anchor(R"(Note {"x": "}"} then {"Target": "cup", "Anchor": ["sink"]})");
    CHECK(a.target == "cup");
    CHECK(a.anchors == Strings{"sink"});
}

TEST_CASE("parse answers: garbage gives an empty target", "[vlm][answer]") {
    for (const char* text : {"", "I cannot help with that.", "{not json at all", "{\"Anchor\": [\"door\"]}",
                             "```json\n{\"Target\": \n```", "{\"Target\": \"\"}"}) {
        const auto a = parse_target_anchor(text);
        CHECK(a.target.empty());
        CHECK(a.raw.is_null());
    }
}

TEST_CASE("choose answers: Predicted ID in its many spellings", "[vlm][answer]") {
    CHECK(parse_predicted_id("Predicted ID: 12").id == 12);
    CHECK(parse_predicted_id("predicted id: 7\nReason: it is the left one.").id == 7);
    CHECK(parse_predicted_id("**Predicted ID**: 12").id == 12);
    CHECK(parse_predicted_id("PREDICTED ID = [4]").id == 4);
    CHECK(parse_predicted_id(R"({"predicted_id": 33, "reason": "closest"})").id == 33);
    CHECK(parse_predicted_id("The predicted ID is 9.").id == 9);
    CHECK(parse_predicted_id("It is ID 12, next to the table.").id == 12);
    CHECK(parse_predicted_id("object id #5").id == 5);
    // A model that corrects itself: the last Predicted ID counts, bare ids do not.
    CHECK(parse_predicted_id("Predicted ID: 3\nWait, ID 4 is closer.\nPredicted ID: 4").id == 4);
    CHECK(parse_predicted_id("Predicted ID: 8 (the chair next to ID 2)").id == 8);
}

TEST_CASE("choose answers: the reason text", "[vlm][answer]") {
    auto p = parse_predicted_id("Predicted ID: 7\nReason: **it is the only chair by the window.**");
    CHECK(p.reason == "it is the only chair by the window.");
    p = parse_predicted_id("Looking at the image.\nPredicted ID: 7\nThe chair faces the desk.");
    CHECK(p.id == 7);
    CHECK(p.reason == "Looking at the image.\nThe chair faces the desk.");
}

TEST_CASE("choose answers: no id", "[vlm][answer]") {
    for (const char* text :
         {"", "I am not sure which one.", "The valid answer is unclear", "Predicted ID: none"}) {
        const auto p = parse_predicted_id(text);
        CHECK_FALSE(p.id.has_value());
    }
    CHECK(parse_predicted_id("I am not sure.").reason == "I am not sure.");
    CHECK_FALSE(parse_predicted_id("Predicted ID: 99999999999999999999").id.has_value());
}

TEST_CASE("lenient json leaves valid JSON alone", "[vlm][answer]") {
    const auto j = parse_lenient_json(R"({"a": "it's, fine", "b": [1, 2.5, true, null]})");
    REQUIRE(j);
    CHECK((*j)["a"] == "it's, fine");
    CHECK((*j)["b"].size() == 4);
    CHECK_FALSE(parse_lenient_json("{\"a\": "));
}

TEST_CASE("answer parsers survive huge and pathological answers", "[vlm][answer]") {
    // std::regex recursion grows with match length: long runs must not reach the stack limit.
    const std::string spaces(200'000, ' ');
    CHECK_FALSE(parse_predicted_id("ID" + spaces + "5").id.has_value());
    CHECK(parse_predicted_id(spaces + "Predicted ID: 5" + spaces).id == 5);
    CHECK(parse_target_anchor("Target:" + spaces + "x").target == "x");
    CHECK(parse_target_anchor(std::string(50000, '{')).target.empty());
    std::string long_target = "Target: ";
    long_target.append(200000, 'a');
    CHECK(parse_target_anchor(long_target).target.size() == 200000);
}
