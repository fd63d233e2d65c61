#include "scene/io.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::TempDir;
using sg::test::write_file;

namespace {

// Eight vertices: a chair over segments 10 and 11, a table over segment 20, one loose vertex, and an
// annotated object whose segment the mesh does not have (real scans contain those).
fs::path write_tiny_scan(const TempDir& dir, const std::string& txt) {
    const fs::path scan = dir / "scene0999_00";
    PlyContent mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0},    {1, 2, 0}, {0, 2, 1},
                      {3, 3, 0}, {4, 3, 0.5f}, {3, 4, 1}, {9, 9, 9}};
    for (uint8_t i = 0; i < 8; ++i)
        mesh.colors.emplace_back(i * 10, 100, 200);
    mesh.faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
    write_ply(scan / "scene0999_00_vh_clean_2.ply", mesh);
    write_file(
        scan / "scene0999_00_vh_clean_2.0.010000.segs.json",
        R"({"params": {}, "sceneId": "scene0999_00", "segIndices": [10, 10, 11, 11, 20, 20, 20, 30]})");
    write_file(scan / "scene0999_00.aggregation.json", R"({"sceneId": "scannet.scene0999_00", "segGroups": [
        {"id": 0, "objectId": 5, "label": "chair", "segments": [10, 11]},
        {"id": 1, "objectId": 7, "label": "table", "segments": [20]},
        {"id": 2, "objectId": 9, "label": "ghost", "segments": [99]}]})");
    write_file(scan / "scene0999_00.txt", txt);
    return scan;
}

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
}

TEST_CASE("a ScanNet scan without an axisAlignment line keeps its frame", "[scene][scannet]") {
    TempDir dir("scannet_noalign");
    const fs::path scan = write_tiny_scan(dir, "sceneType = Bedroom\n");
    const Scene scene = read_scannet_folder(scan / ""); // a trailing slash still names the scan
    CHECK(scene.name == "scene0999_00");
    CHECK(scene.points.positions[5] == glm::vec3(4, 3, 0.5f));
    const Object* table = scene.find(7);
    REQUIRE(table);
    check_box(table->box, {3.5f, 3.5f, 0.5f}, {1.0f, 1.0f, 1.0f});
}
