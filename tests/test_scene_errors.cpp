// Every family of bad input must fail with an sg::Error that names the file and the problem.
#include "scene/io.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Contains;
using sg::test::Bytes;
using sg::test::TempDir;
using sg::test::write_file;

namespace {

const std::string kXyzHeader = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";

std::string ascii_ply(const std::string& elements, const std::string& body) {
    return "ply\nformat ascii 1.0\n" + elements + "end_header\n" + body;
}

// A minimal valid ScanNet scan folder; tests then delete or break one file.
fs::path write_scan(const TempDir& dir) {
    const fs::path scan = dir / "scene0001_00";
    PlyContent mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.faces = {{0, 1, 2}};
    write_ply(scan / "scene0001_00_vh_clean_2.ply", mesh);
    write_file(scan / "scene0001_00.aggregation.json",
               R"({"segGroups": [{"objectId": 0, "label": "chair", "segments": [5]}]})");
    write_file(scan / "scene0001_00_vh_clean_2.0.010000.segs.json", R"({"segIndices": [5, 5, 5]})");
    write_file(scan / "scene0001_00.txt", "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n");
    return scan;
}

} // namespace

TEST_CASE("a file that is not a PLY", "[scene][errors]") {
    TempDir dir("err_magic");
    const auto path = dir / "a.ply";
    write_file(path, "solid ascii stl\n");
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("not a PLY file"));
}

TEST_CASE("a PLY with an unknown format", "[scene][errors]") {
    TempDir dir("err_format");
    const auto path = dir / "a.ply";
    write_file(path, "ply\nformat binary_middle_endian 1.0\n" + kXyzHeader + "end_header\n");
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("line 2") &&
                                          Contains("unknown format 'binary_middle_endian'"));
}

TEST_CASE("a PLY with an unknown property type", "[scene][errors]") {
    TempDir dir("err_type");
    const auto path = dir / "a.ply";
    write_file(path, ascii_ply(kXyzHeader + "property half w\n", "0 0 0 0\n"));
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("line 7") &&
                                          Contains("unknown property type 'half'"));
}

TEST_CASE("a PLY without z", "[scene][errors]") {
    TempDir dir("err_noz");
    const auto path = dir / "a.ply";
    write_file(path, ascii_ply("element vertex 1\nproperty float x\nproperty float y\n", "0 0\n"));
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("no property 'z'"));
}

TEST_CASE("a truncated binary PLY names the byte offset", "[scene][errors]") {
    TempDir dir("err_truncated");
    const auto path = dir / "a.ply";
    const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 10\n"
                               "property float x\nproperty float y\nproperty float z\nend_header\n";
    Bytes body;
    for (int i = 0; i < 5; ++i)
        body.put(1.0f).put(2.0f).put(3.0f);
    body.put(1.0f); // half a record
    write_file(path, header + body.str());
    const std::string offset = std::to_string(header.size() + 5 * 12);
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("truncated") &&
                                          Contains("byte offset " + offset) && Contains("vertex 5 of 10"));
}

TEST_CASE("an ascii PLY with more declared vertices than lines names the line", "[scene][errors]") {
    TempDir dir("err_count");
    const auto path = dir / "a.ply";
    write_file(path, ascii_ply("element vertex 5\nproperty float x\nproperty float y\nproperty float z\n",
                               "0 0 0\n1 1 1\n2 2 2\n"));
    // 7 header lines, vertices on lines 8-10: the fourth vertex would start on line 11.
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("truncated") &&
                                          Contains("line 11") && Contains("vertex 3 of 5"));
}

TEST_CASE("an ascii value that is not a number", "[scene][errors]") {
    TempDir dir("err_nan_token");
    const auto path = dir / "a.ply";
    write_file(path, ascii_ply(kXyzHeader, "0 0 0\n1 one 1\n2 2 2\n"));
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("line 9") && Contains("'one'"));
}

TEST_CASE("a non-finite coordinate names the vertex", "[scene][errors]") {
    TempDir dir("err_nonfinite");
    const auto ascii = dir / "a.ply";
    write_file(ascii, ascii_ply(kXyzHeader, "0 0 0\n1 1 1\n2 nan 2\n"));
    CHECK_THROWS_WITH(read_ply(ascii), Contains(ascii.string()) && Contains("line 10") &&
                                           Contains("vertex 2") && Contains("non-finite"));

    const auto binary = dir / "b.ply";
    Bytes body;
    body.put(0.0f).put(0.0f).put(0.0f).put(std::numeric_limits<float>::infinity()).put(0.0f).put(0.0f);
    const std::string header = "ply\nformat binary_little_endian 1.0\n" + kXyzHeader + "end_header\n";
    write_file(binary, header + body.str());
    CHECK_THROWS_WITH(read_ply(binary), Contains(binary.string()) && Contains("vertex 1") &&
                                            Contains("byte offset " + std::to_string(header.size() + 12)));
}

TEST_CASE("a face index out of range names the face", "[scene][errors]") {
    TempDir dir("err_face");
    const auto path = dir / "a.ply";
    write_file(path, ascii_ply(kXyzHeader + "element face 2\nproperty list uchar int vertex_indices\n",
                               "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n"));
    CHECK_THROWS_WITH(read_ply(path), Contains(path.string()) && Contains("face 1") &&
                                          Contains("vertex index 3") && Contains("out of range"));
}

TEST_CASE("ScanNet folders with a missing file name it", "[scene][errors][scannet]") {
    TempDir dir("err_scannet");
    const fs::path scan = write_scan(dir);
    REQUIRE(read_scannet_folder(scan).objects.size() == 1);

    SECTION("aggregation") {
        const auto missing = scan / "scene0001_00.aggregation.json";
        fs::remove(missing);
        CHECK_THROWS_WITH(load_scene(scan), Contains(missing.string()) && Contains("no such file"));
    }
    SECTION("segmentation") {
        const auto missing = scan / "scene0001_00_vh_clean_2.0.010000.segs.json";
        fs::remove(missing);
        CHECK_THROWS_WITH(load_scene(scan), Contains(missing.string()) && Contains("no such file"));
    }
    SECTION("metadata txt") {
        const auto missing = scan / "scene0001_00.txt";
        fs::remove(missing);
        CHECK_THROWS_WITH(load_scene(scan), Contains(missing.string()) && Contains("no such file"));
    }
    SECTION("malformed axisAlignment") {
        write_file(scan / "scene0001_00.txt", "sceneType = Kitchen\naxisAlignment = 1 0 0 0 1 0\n");
        CHECK_THROWS_WITH(load_scene(scan), Contains("scene0001_00.txt") && Contains("line 2") &&
                                                Contains("expected 16 numbers") && Contains("got 6"));
        write_file(scan / "scene0001_00.txt", "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 x\n");
        CHECK_THROWS_WITH(load_scene(scan),
                          Contains("scene0001_00.txt") && Contains("'x' is not a finite number"));
    }
    SECTION("segment count that does not match the mesh") {
        write_file(scan / "scene0001_00_vh_clean_2.0.010000.segs.json", R"({"segIndices": [5, 5]})");
        CHECK_THROWS_WITH(load_scene(scan), Contains("segs.json") && Contains("has 2 entries") &&
                                                Contains("mesh has 3 vertices"));
    }
}

TEST_CASE("OLT entries with a missing field or a wrong type", "[scene][errors][olt]") {
    TempDir dir("err_olt");
    const auto path = dir / "objects.json";
    write_file(path, R"([{"bbox_id": 0, "target": "chair", "bbox_3d": [0,0,0,1,1,1]},
                         {"bbox_id": 1, "bbox_3d": [0,0,0,1,1,1]}])");
    CHECK_THROWS_WITH(load_scene(path), Contains(path.string() + "[1].target") && Contains("missing"));
    write_file(path, R"([{"bbox_id": 0, "target": "chair", "bbox_3d": "box"}])");
    CHECK_THROWS_WITH(load_scene(path), Contains(path.string() + "[0].bbox_3d") && Contains("expected"));
    write_file(path, R"([{"bbox_id": 0, "target": 5, "bbox_3d": [0,0,0,1,1,1]}])");
    CHECK_THROWS_WITH(load_scene(path),
                      Contains(path.string() + "[0].target") && Contains("expected a string"));
}

TEST_CASE("a path that does not exist", "[scene][errors]") {
    TempDir dir("err_nopath");
    const auto path = dir / "nothing_here";
    CHECK_THROWS_WITH(load_scene(path), path.string() + ": no such file or directory");
}

TEST_CASE("a folder that is neither scene format lists what was looked for", "[scene][errors]") {
    TempDir dir("err_folder");
    write_file(dir / "readme.txt", "hello");
    CHECK_THROWS_WITH(load_scene(dir.path()), Contains(dir.path().string()) && Contains("points.ply") &&
                                                  Contains("objects.json") && Contains("_vh_clean_2.ply"));
}

TEST_CASE("an empty scene is refused", "[scene][errors]") {
    TempDir dir("err_empty");
    write_file(dir / "empty.json", "[]");
    CHECK_THROWS_WITH(load_scene(dir / "empty.json"), Contains("empty.json") && Contains("empty scene"));
    write_file(dir / "empty.ply", ascii_ply("element vertex 0\nproperty float x\nproperty float y\n"
                                            "property float z\n",
                                            ""));
    CHECK_THROWS_WITH(load_scene(dir / "empty.ply"), Contains("empty.ply") && Contains("empty scene"));
}
