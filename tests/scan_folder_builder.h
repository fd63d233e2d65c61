#pragma once
// A tiny ScanNet scan folder written by the test itself: eight mesh vertices, a chair over segments 10
// and 11, a table over segment 20, one loose vertex, and an annotated object whose segment the mesh does
// not have (real scans contain those). Tests choose the .txt and where the aggregation goes.
#include "scene/io.h"
#include "scene_test_files.h"

#include <string>

namespace sg::test {

inline constexpr const char* kTinyScanGroups = R"({"sceneId": "scannet.scene0999_00", "segGroups": [
    {"id": 0, "objectId": 5, "label": "chair", "segments": [10, 11]},
    {"id": 1, "objectId": 7, "label": "table", "segments": [20]},
    {"id": 2, "objectId": 9, "label": "ghost", "segments": [99]}]})";

inline fs::path write_tiny_scan(const TempDir& dir, const std::string& txt,
                                const std::string& aggregation_name = "scene0999_00.aggregation.json",
                                const std::string& aggregation = kTinyScanGroups) {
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
    write_file(scan / aggregation_name, aggregation);
    write_file(scan / "scene0999_00.txt", txt);
    return scan;
}

inline constexpr const char* kIdentityAlignment = "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n";

} // namespace sg::test
