// The offline agent never crashes and never sees the answer: empty and unknown queries, tiny scenes,
// an anchor of the target's own class, and the compile-time guarantee that agents only get QueryText.
#include "agent/offline_agent.h"
#include "eval/query.h"
#include "ground_no_render.h"
#include "scene_builders.h"

#include <catch2/catch.hpp>

#include <type_traits>

using namespace sg;
using sg::test::box_object;

namespace {
template <class T>
concept CarriesTargetId = requires(const T& t) {
    t.target_id;
};
template <class T>
concept CarriesTargetLabel = requires(const T& t) {
    t.target_label;
};
template <class T>
concept CarriesGtBox = requires(const T& t) {
    t.gt_box;
};

// What an agent is handed has no answer in it; the scorer's GroundTruth does.
static_assert(!CarriesTargetId<QueryText> && !CarriesTargetLabel<QueryText> && !CarriesGtBox<QueryText>);
static_assert(CarriesTargetId<GroundTruth>);
static_assert(std::is_same_v<decltype(&OfflineAgent::parse),
                             ParsedQuery (OfflineAgent::*)(const QueryText&, const std::vector<std::string>&,
                                                           std::vector<Exchange>&)>);
static_assert(std::is_same_v<decltype(&OfflineAgent::choose),
                             Choice (OfflineAgent::*)(const ChoiceContext&, std::vector<Exchange>&)>);
static_assert(std::is_same_v<std::remove_cvref_t<decltype(std::declval<ChoiceContext>().query)>, QueryText>);

Scene three_chairs() {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "chair", {0.0f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(2, "chair", {0.6f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(3, "chair", {-2.5f, 2.5f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(4, "table", {2.0f, -2.0f, 0.4f}, {1.0f, 1.0f, 0.8f}));
    return s;
}

GroundingTrace run(const Scene& s, const std::string& utterance) {
    OfflineAgent agent;
    return sg::test::ground_no_render(s, QueryText{"q", s.name, utterance}, agent);
}
} // namespace

TEST_CASE("an empty query still yields an object and a log", "[agent][robust]") {
    const auto t = run(three_chairs(), "");
    CHECK(t.predicted_id.has_value());
    REQUIRE(t.exchanges.size() == 2);
    CHECK(t.exchanges[0].stage == "parse");
    CHECK(t.exchanges[1].stage == "choose");
}

TEST_CASE("a query naming nothing in the scene considers every object", "[agent][robust]") {
    const Scene s = three_chairs();
    const auto t = run(s, "the zebra next to the giraffe");
    CHECK(t.target_labels.empty());
    CHECK(t.candidate_ids.size() == s.objects.size());
    CHECK(t.predicted_id.has_value());
}

TEST_CASE("a scene with one object, and a scene with none", "[agent][robust]") {
    Scene one;
    one.objects.push_back(box_object(7, "lamp", {0, 0, 0.5f}, {0.3f, 0.3f, 1.0f}));
    CHECK(run(one, "the lamp on the left of the bed").predicted_id == 7);
    CHECK(run(one, "the chair").predicted_id == 7);
    const auto empty = run(Scene{}, "the chair");
    CHECK_FALSE(empty.predicted_id.has_value());
}

TEST_CASE("an anchor of the target's own class", "[agent][robust]") {
    const Scene s = three_chairs();
    const auto next = run(s, "the chair next to the other chair");
    REQUIRE(next.predicted_id);
    CHECK((*next.predicted_id == 1 || *next.predicted_id == 2));
    CHECK(run(s, "the chair farthest from the other chairs").predicted_id == 3);
    // "facing the chairs": the engine anchors on the candidates' centroid, not on nothing.
    const auto facing = run(s, "facing the chairs the chair on the right");
    CHECK(facing.pseudo_anchor);
    CHECK(facing.predicted_id.has_value());
}

TEST_CASE("the choose exchange explains the pick", "[agent][robust]") {
    const auto t = run(three_chairs(), "the chair closest to the table");
    REQUIRE(t.exchanges.size() == 2);
    const auto& parse = t.exchanges[0];
    CHECK(parse.meta["structure"]["target"]["phrase"] == "chair");
    const auto& choose = t.exchanges[1];
    REQUIRE(choose.meta["relations"].size() == 1);
    CHECK(choose.meta["relations"][0]["kind"] == "closest");
    CHECK(choose.meta["relations"][0]["anchor_ids"] == nlohmann::json::array({4}));
    CHECK(choose.meta["relations"][0]["scores"].size() == 3);
    CHECK(choose.meta["candidates"].size() == 3);
    CHECK(choose.meta["chosen"] == 2);
    CHECK(choose.response.find("Predicted ID: 2") != std::string::npos);
}

TEST_CASE("choose judges the parse it is given, not the utterance", "[agent][robust]") {
    const Scene s = three_chairs();
    OfflineAgent agent;
    std::vector<Exchange> log;
    // The utterance asks for the farthest chair (3); the parses say otherwise, and choose follows them.
    const QueryText q{"q", s.name, "the chair farthest from the table"};
    SECTION("another agent's parse: target and anchors only, each anchor read as near") {
        ParsedQuery foreign;
        foreign.target = "chair";
        foreign.anchors = {"table"};
        const ChoiceContext ctx{q, s, foreign, {1, 2, 3}, {4}, Camera{}, nullptr, "", {1, 2, 3, 4}};
        CHECK(agent.choose(ctx, log).id == 2);
    }
    SECTION("an offline parse of another utterance") {
        const ParsedQuery closest =
            agent.parse(QueryText{"q", s.name, "the chair closest to the table"}, {"chair", "table"}, log);
        REQUIRE(closest.structure);
        const ChoiceContext ctx{q, s, closest, {1, 2, 3}, {4}, Camera{}, nullptr, "", {1, 2, 3, 4}};
        CHECK(agent.choose(ctx, log).id == 2);
    }
    SECTION("the offline parse of this utterance") {
        const ParsedQuery farthest = agent.parse(q, {"chair", "table"}, log);
        const ChoiceContext ctx{q, s, farthest, {1, 2, 3}, {4}, Camera{}, nullptr, "", {1, 2, 3, 4}};
        CHECK(agent.choose(ctx, log).id == 3);
    }
}

TEST_CASE("odd and random utterances never crash parse or choose", "[agent][robust]") {
    const Scene s = three_chairs();
    std::vector<std::string> odd = {"",
                                    ".",
                                    "?!;:,",
                                    "the the the the",
                                    "left right left right of of of",
                                    "between",
                                    "between the chair and",
                                    "not not not the one by",
                                    "second third fourth from the",
                                    "it's isn't doesn't can't won't",
                                    "\xc3\xa9\xc3\xa8 chair \xe2\x80\x94 table",
                                    std::string(5000, 'a'),
                                    "facing facing facing looking at standing at with your back to",
                                    "the chair with no chairs with two chairs with the most chairs"};
    // A fixed pseudo-random mix of relation words, object words and fillers.
    const char* words[] = {"the",  "chair",  "table",  "left", "of",      "next", "to",      "not",
                           "it",   "is",     "on",     "top",  "between", "and",  "facing",  "second",
                           "from", "one",    "with",   "two",  ".",       "its",  "closest", "far",
                           "back", "corner", "middle", "room", "wall",    "by",   "itself"};
    unsigned state = 12345u;
    for (int n = 0; n < 300; ++n) {
        std::string u;
        const int len = 1 + int(state % 17);
        for (int k = 0; k < len; ++k) {
            state = state * 1103515245u + 12345u;
            u += words[(state >> 16) % (sizeof words / sizeof *words)];
            u += ' ';
        }
        odd.push_back(u);
    }
    for (const auto& u : odd) {
        INFO(u.substr(0, 80));
        GroundingTrace t;
        REQUIRE_NOTHROW(t = run(s, u));
        CHECK(t.predicted_id.has_value());
    }
}
