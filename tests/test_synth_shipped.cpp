// The shipped synthetic scenes (data/scenes, made by `seeground synth --all`) read back through the
// project's own readers: scene folder, OLT and queries.
#include "eval/query.h"
#include "scene/io.h"
#include "test_skip.h"
#include "util/json_file.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;

TEST_CASE("shipped synthetic scenes load, and every query names an object with its box", "[synth][shipped]") {
    const fs::path root = fs::path(SG_SOURCE_DIR) / "data" / "scenes";
    if (!fs::exists(root / "index.json")) SG_SKIP_TEST("data/scenes not generated");
    const auto index = sg::read_json_file(root / "index.json");
    REQUIRE(index["scenes"].size() >= 6);
    uintmax_t bytes = 0;
    for (const auto& de : fs::recursive_directory_iterator(root))
        if (de.is_regular_file()) bytes += de.file_size();
    CHECK(bytes <= 20u * 1024 * 1024);
    for (const auto& entry : index["scenes"]) {
        const fs::path dir = root / entry["path"].get<std::string>();
        INFO(dir.string());
        const sg::Scene s = sg::read_scene_folder(dir);
        REQUIRE(s.mesh);
        CHECK(!s.mesh->empty());
        CHECK(s.objects.size() == entry["objects"].get<size_t>());
        for (const auto& o : s.objects) {
            CHECK(!o.point_indices.empty());
            CHECK(o.extra.contains("color_name"));
            CHECK(o.extra.contains("model"));
        }
        const auto queries = sg::read_queries_jsonl(dir / "queries.jsonl");
        CHECK(queries.size() == entry["queries"].get<size_t>());
        for (const auto& q : queries) {
            CHECK(q.truth.dataset == "synth");
            CHECK(q.text.scene_id == entry["id"].get<std::string>());
            const sg::Object* t = s.find(q.truth.target_id);
            REQUIRE(t);
            CHECK(t->label == q.truth.target_label);
            CHECK(sg::iou(t->box, q.truth.gt_box) == Approx(1.0f));
        }
    }
}
