// The offline agent on predicted boxes with a detector's score: it trusts well-scored boxes more as
// candidates, as anchors and in picks, and `--ranked-olt` scores a table by its order.
#include "agent/duplicate_detections.h"
#include "agent/offline_agent.h"
#include "cli_runner.h"
#include "ground_no_render.h"
#include "scene/io.h"
#include "scene_builders.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Matchers::Contains;
using sg::test::box_object;
using sg::test::TempDir;
using sg::test::write_file;

namespace {
Object scored(Object o, float score) {
    o.score = score;
    return o;
}

std::optional<int> ask(const Scene& s, const std::string& utterance, const ScoringParams& p = {}) {
    OfflineAgent agent(p);
    return sg::test::ground_no_render(s, QueryText{"q", s.name, utterance}, agent).predicted_id;
}

// Chair 1 sits at a table the detector doubts; chair 2 a little farther from one it is sure of.
Scene chairs_at_tables() {
    Scene s = test::room_scene();
    s.objects.push_back(box_object(1, "chair", {-1.0f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(box_object(2, "chair", {1.5f, 0.0f, 0.45f}, {0.5f, 0.5f, 0.9f}));
    s.objects.push_back(scored(box_object(3, "table", {-1.0f, 0.6f, 0.4f}, {1.0f, 0.6f, 0.8f}), 0.1f));
    s.objects.push_back(scored(box_object(4, "table", {1.5f, 0.8f, 0.4f}, {1.0f, 0.6f, 0.8f}), 1.0f));
    return s;
}
} // namespace

TEST_CASE("the box a detector ranks higher wins a tie", "[agent][detections]") {
    Scene s = test::room_scene();
    s.objects.push_back(scored(box_object(1, "chair", {-1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}), 0.2f));
    s.objects.push_back(scored(box_object(2, "chair", {1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}), 0.9f));
    CHECK(ask(s, "the chair") == 2);
    ScoringParams off;
    off.detection_weight = 0.0f;
    CHECK(ask(s, "the chair", off) == 1); // the first listed, as for annotated boxes

    OfflineAgent agent;
    const auto t = sg::test::ground_no_render(s, QueryText{"q", s.name, "the chair"}, agent);
    const auto& choose = t.exchanges.back();
    CHECK(choose.meta["candidates"][1]["detector_score"] == Approx(0.9));
    CHECK_THAT(choose.response, Contains("detector 0.90"));
}

TEST_CASE("a doubted anchor seems farther away", "[agent][detections]") {
    const Scene s = chairs_at_tables();
    CHECK(ask(s, "the chair next to the table") == 2);
    ScoringParams off;
    off.anchor_doubt_m = 0.0f;
    CHECK(ask(s, "the chair next to the table", off) == 1);
    Scene unscored = s;
    for (auto& o : unscored.objects)
        o.score.reset();
    CHECK(ask(unscored, "the chair next to the table") == 1);
}

TEST_CASE("picks are made among the boxes the detector believes in", "[agent][detections]") {
    Scene s = test::room_scene();
    s.objects.push_back(scored(box_object(1, "chair", {-1.0f, 1.0f, 0.45f}, {0.5f, 0.5f, 0.9f}), 0.9f));
    s.objects.push_back(scored(box_object(2, "chair", {1.0f, 1.0f, 0.45f}, {0.6f, 0.6f, 0.9f}), 0.8f));
    s.objects.push_back(scored(box_object(3, "chair", {0.0f, -1.5f, 0.5f}, {1.2f, 1.2f, 1.0f}), 0.1f));
    CHECK(ask(s, "the biggest chair") == 2);
    ScoringParams any;
    any.pick_min_score = 0.0f;
    CHECK(ask(s, "the biggest chair", any) == 3);
    // When no box in the running scores that well, the pick is made among all of them.
    ScoringParams strict;
    strict.pick_min_score = 0.95f;
    CHECK(ask(s, "the biggest chair", strict) == 3);
}

TEST_CASE("of two duplicate detections the better-scored one stays", "[agent][detections]") {
    const Object big = scored(box_object(1, "chair", {0, 0, 0.45f}, {0.5f, 0.5f, 0.9f}), 0.3f);
    const Object small = scored(box_object(2, "chair", {0, 0, 0.45f}, {0.45f, 0.45f, 0.85f}), 0.8f);
    auto kept = without_duplicate_detections({&big, &small}, 0.4f, 0.0f);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0]->id == 2);
    Object big_unscored = big, small_unscored = small;
    big_unscored.score.reset();
    small_unscored.score.reset();
    kept = without_duplicate_detections({&big_unscored, &small_unscored}, 0.4f, 0.0f);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0]->id == 1); // without scores, the fuller box
}

TEST_CASE("seeground ground --ranked-olt scores a detector's table by its order", "[cli][detections]") {
    TempDir dir("cli_ranked");
    // Chair 1 is nearest a table, but the detector listed that table last; chair 2 sits a little
    // farther from the table it listed first.
    write_file(dir / "pred.json", R"([
        {"bbox_id": 0, "target": "radiator", "bbox_3d": [-2.95,-2.95,0.5,0.1,0.1,1.0]},
        {"bbox_id": 4, "target": "table", "bbox_3d": [1.5,0.8,0.4,1.0,0.6,0.8]},
        {"bbox_id": 2, "target": "chair", "bbox_3d": [1.5,0.0,0.45,0.5,0.5,0.9]},
        {"bbox_id": 1, "target": "chair", "bbox_3d": [-1.0,0.0,0.45,0.5,0.5,0.9]},
        {"bbox_id": 5, "target": "radiator", "bbox_3d": [2.95,2.95,1.25,0.1,0.1,2.5]},
        {"bbox_id": 6, "target": "lamp", "bbox_3d": [-2.5,2.5,0.8,0.3,0.3,1.6]},
        {"bbox_id": 3, "target": "table", "bbox_3d": [-1.0,0.6,0.4,1.0,0.6,0.8]}])");
    const std::string base =
        "ground " + (dir / "pred.json").string() + " 'the chair next to the table' --no-render --out ";
    const auto plain = test::run_cli(base + (dir / "plain").string());
    REQUIRE(plain.exit_code == 0);
    CHECK_THAT(plain.output, Contains("answer: id 1 "));
    const auto ranked = test::run_cli(base + (dir / "ranked").string() + " --ranked-olt");
    REQUIRE(ranked.exit_code == 0);
    CHECK_THAT(ranked.output, Contains("answer: id 2 "));
}
