#include "scan_folder_builder.h"
#include "scene/io.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Contains;
using sg::test::TempDir;
using sg::test::write_file;
using sg::test::write_tiny_scan;

namespace {

void check_box(const Box& box, glm::vec3 center, glm::vec3 size) {
    for (int k = 0; k < 3; ++k) {
        CHECK(box.center[k] == Approx(center[k]).margin(1e-6));
        CHECK(box.size[k] == Approx(size[k]).margin(1e-6));
    }
}

} // namespace

TEST_CASE("a ScanNet scan folder is axis-aligned and split into its objects", "[scene][scannet]") {
    TempDir dir("scannet");
    // Rotate 90 degrees about z, then move by (1, 2, 3): (x, y, z) -> (1 - y, 2 + x, 3 + z).
    const fs::path scan = write_tiny_scan(dir, "colorHeight = 968\n"
                                               "axisAlignment = 0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1\n"
                                               "sceneType = Bedroom\n");
    const Scene scene = read_scannet_folder(scan);

    CHECK(scene.name == "scene0999_00");
    CHECK(scene.source == scan.string());
    REQUIRE(scene.points.size() == 8);
    CHECK(scene.points.positions[2].x == Approx(-1.0f));
    CHECK(scene.points.positions[2].y == Approx(3.0f));
    CHECK(scene.points.positions[2].z == Approx(3.0f));
    CHECK(scene.points.colors[3] == Rgb8(30, 100, 200));
    REQUIRE(scene.mesh);
    CHECK(scene.mesh->faces.size() == 3);
    CHECK(scene.mesh->positions == scene.points.positions);

    REQUIRE(scene.objects.size() == 2); // the ghost object has no vertices and is skipped
    const Object* chair = scene.find(5);
    REQUIRE(chair);
    CHECK(chair->label == "chair");
    CHECK(chair->point_indices == std::vector<uint32_t>{0, 1, 2, 3});
    check_box(chair->box, {0.0f, 2.5f, 3.5f}, {2.0f, 1.0f, 1.0f});

    const Object* table = scene.find(7);
    REQUIRE(table);
    CHECK(table->label == "table");
    CHECK(table->point_indices == std::vector<uint32_t>{4, 5, 6});
    check_box(table->box, {-2.5f, 5.5f, 3.5f}, {1.0f, 1.0f, 1.0f});
    CHECK(scene.find(9) == nullptr);
    // Aligned and complete but for the ghost: that is the only thing said.
    REQUIRE(scene.load_warnings.size() == 1);
    CHECK_THAT(scene.load_warnings[0], Contains("object 9 (ghost) has no vertices"));
}

TEST_CASE("a ScanNet v1 scan (no axisAlignment line) keeps its frame and says so", "[scene][scannet]") {
    TempDir dir("scannet_noalign");
    const fs::path scan = write_tiny_scan(dir, "sceneType = Bedroom\n");
    const Scene scene = read_scannet_folder(scan / ""); // a trailing slash still names the scan
    CHECK(scene.name == "scene0999_00");
    CHECK(scene.points.positions[5] == glm::vec3(4, 3, 0.5f));
    const Object* table = scene.find(7);
    REQUIRE(table);
    check_box(table->box, {3.5f, 3.5f, 0.5f}, {1.0f, 1.0f, 1.0f});
    REQUIRE(scene.load_warnings.size() == 2); // the missing alignment, then the ghost
    CHECK_THAT(scene.load_warnings[0], Contains("scene0999_00.txt") && Contains("no axisAlignment") &&
                                           Contains("unaligned") && Contains("--require-alignment"));
    // load_scene, the path every command takes, carries the warning too.
    CHECK(load_scene(scan).load_warnings == scene.load_warnings);
}

TEST_CASE("require_alignment makes a scan without axisAlignment an error", "[scene][scannet]") {
    TempDir dir("scannet_require");
    const fs::path scan = write_tiny_scan(dir, "sceneType = Bedroom\n");
    CHECK_THROWS_WITH(load_scene(scan, LoadOptions{true}), Contains((scan / "scene0999_00.txt").string()) &&
                                                               Contains("no axisAlignment") &&
                                                               Contains("required"));
    // An aligned scan passes the requirement.
    write_file(scan / "scene0999_00.txt", sg::test::kIdentityAlignment);
    CHECK(load_scene(scan, LoadOptions{true}).objects.size() == 2);
}

TEST_CASE("an all-zero or singular axisAlignment is an error, not a flattened scene", "[scene][scannet]") {
    TempDir dir("scannet_singular");
    const fs::path scan = write_tiny_scan(dir, "axisAlignment = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
    CHECK_THROWS_WITH(read_scannet_folder(scan),
                      Contains("scene0999_00.txt: line 1: axisAlignment") && Contains("all zeros"));
    // Rows two and three equal: the scan would collapse onto a plane. A translation alone does not help.
    write_file(scan / "scene0999_00.txt",
               "sceneType = Office\naxisAlignment = 1 0 0 5 0 1 0 0 0 1 0 0 0 0 0 1\n");
    CHECK_THROWS_WITH(read_scannet_folder(scan), Contains("line 2: axisAlignment") && Contains("singular"));
    // A mirror (determinant -1) is not singular, but it swaps left and right in every view-dependent
    // description: refused too (issue 31), see test_hardening_deep.cpp.
    write_file(scan / "scene0999_00.txt", "axisAlignment = -1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n");
    CHECK_THROWS_WITH(read_scannet_folder(scan), Contains("line 1: axisAlignment") && Contains("mirrors"));
}

TEST_CASE("the _vh_clean aggregation is read when the scan has no .aggregation.json", "[scene][scannet]") {
    TempDir dir("scannet_vh_clean_agg");
    const fs::path scan =
        write_tiny_scan(dir, sg::test::kIdentityAlignment, "scene0999_00_vh_clean.aggregation.json");
    const Scene scene = load_scene(scan);
    REQUIRE(scene.objects.size() == 2);
    CHECK(scene.find(5)->label == "chair");
    CHECK(scene.find(7)->point_indices == std::vector<uint32_t>{4, 5, 6});
    REQUIRE_FALSE(scene.load_warnings.empty());
    CHECK_THAT(scene.load_warnings[0], Contains("no scene0999_00.aggregation.json") &&
                                           Contains("scene0999_00_vh_clean.aggregation.json"));

    SECTION("the primary file wins when both are there") {
        write_file(scan / "scene0999_00.aggregation.json",
                   R"({"segGroups": [{"objectId": 1, "label": "sofa", "segments": [10, 11, 20]}]})");
        const Scene both = load_scene(scan);
        REQUIRE(both.objects.size() == 1);
        CHECK(both.objects[0].label == "sofa");
        CHECK(both.load_warnings.empty());
    }
    SECTION("an aggregation over another segmentation is flagged") {
        write_file(scan / "scene0999_00_vh_clean.aggregation.json",
                   R"({"segmentsFile": "scannet.scene0999_00_vh_clean.segs.json",
                       "segGroups": [{"objectId": 1, "label": "sofa", "segments": [10]}]})");
        const Scene other = load_scene(scan);
        CHECK(other.load_warnings.size() == 2);
        CHECK_THAT(other.load_warnings.back(), Contains("scene0999_00_vh_clean.segs.json") &&
                                                   Contains("objects may be missing or wrong"));
    }
    SECTION("neither file: the error names both") {
        fs::remove(scan / "scene0999_00_vh_clean.aggregation.json");
        CHECK_THROWS_WITH(load_scene(scan), Contains("scene0999_00.aggregation.json") &&
                                                Contains("no such file") &&
                                                Contains("scene0999_00_vh_clean.aggregation.json"));
    }
}
