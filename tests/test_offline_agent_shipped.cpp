// The offline agent over the shipped synthetic scenes' own queries (data/scenes), through the engine
// with rendering off, as `seeground eval` runs it. The floor guards against parser or scoring changes
// that quietly lose accuracy on scenes whose answers are known exactly.
#include "agent/offline_agent.h"
#include "eval/query.h"
#include "ground_no_render.h"
#include "scene/io.h"
#include "test_skip.h"
#include "util/json_file.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;

TEST_CASE("the offline agent keeps its accuracy on the shipped scenes' queries", "[agent][shipped]") {
    const fs::path root = fs::path(SG_SOURCE_DIR) / "data" / "scenes";
    if (!fs::exists(root / "index.json")) SG_SKIP_TEST("data/scenes not generated");
    const auto index = sg::read_json_file(root / "index.json");
    sg::OfflineAgent agent;
    int total = 0, correct = 0;
    for (const auto& entry : index["scenes"]) {
        const fs::path dir = root / entry["path"].get<std::string>();
        const sg::Scene scene = sg::read_scene_folder(dir);
        for (const auto& q : sg::read_queries_jsonl(dir / "queries.jsonl")) {
            const auto trace = sg::test::ground_no_render(scene, q.text, agent);
            ++total;
            if (trace.predicted_id && *trace.predicted_id == q.truth.target_id) ++correct;
        }
    }
    REQUIRE(total > 0);
    const double accuracy = 100.0 * correct / total;
    INFO("accuracy " << accuracy << " % (" << correct << " of " << total << ")");
    // Measured 94.2 % (276 of 293) when this floor was set; a few points of slack for honest trade-offs.
    CHECK(accuracy >= 91.0);
}
