// OLT "score" fields, and a detector's listing order standing in for them.
#include "scene/io.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Matchers::Contains;
using sg::test::TempDir;
using sg::test::write_file;

TEST_CASE("OLT scores are read and written and listing order can stand in for them",
          "[scene][olt][detections]") {
    TempDir dir("olt_scores");
    const auto path = dir / "pred.json";
    write_file(path, R"([{"bbox_id": 4, "target": "chair", "bbox_3d": [0,0,0,1,1,1], "score": 0.25},
                         {"bbox_id": 9, "target": "table", "bbox_3d": [2,0,0,1,1,1]},
                         {"bbox_id": 2, "target": "lamp", "bbox_3d": [4,0,0,1,1,1]},
                         {"bbox_id": 7, "target": "door", "bbox_3d": [6,0,0,1,1,1]}])");
    auto objects = read_olt(path);
    REQUIRE(objects.size() == 4);
    CHECK(objects[0].score == 0.25f);
    CHECK_FALSE(objects[1].score);
    CHECK_FALSE(objects[0].extra.contains("score")); // a field, not a verbatim extra

    score_by_listing_order(objects);
    CHECK(objects[0].score == 0.25f); // a detector's own score is kept
    CHECK(objects[1].score == Approx(0.75f));
    CHECK(objects[2].score == Approx(0.5f));
    CHECK(objects[3].score == Approx(0.25f));

    write_olt(dir / "back.json", objects);
    const auto back = read_olt(dir / "back.json");
    CHECK(back[2].score == Approx(0.5f));

    write_file(path, R"([{"bbox_id": 0, "target": "chair", "bbox_3d": [0,0,0,1,1,1], "score": "high"}])");
    CHECK_THROWS_WITH(read_olt(path), Contains(path.string() + "[0].score") && Contains("finite number"));
    write_file(path, R"([{"bbox_id": 0, "target": "chair", "bbox_3d": [0,0,0,1,1,1], "score": 1e300}])");
    CHECK_THROWS_WITH(read_olt(path), Contains(path.string() + "[0].score"));
}
