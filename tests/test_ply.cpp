#include "scene/io.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::Bytes;
using sg::test::TempDir;
using sg::test::write_file;

namespace {

PlyContent sample_points() {
    PlyContent c;
    c.positions = {{0.0f, 0.0f, 0.0f}, {1.5f, -2.25f, 3.0f}, {0.1f, 0.2f, 0.3f}, {-1e3f, 7e-4f, 42.0f}};
    c.colors = {{0, 0, 0}, {255, 128, 1}, {10, 20, 30}, {200, 201, 202}};
    c.instance_ids = {-1, 3, 3, 70000};
    return c;
}

PlyContent sample_mesh() {
    PlyContent c;
    c.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    c.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {9, 9, 9}};
    c.faces = {{0, 1, 2}, {0, 2, 3}};
    return c;
}

} // namespace

TEST_CASE("PLY round trip keeps points, colours, instance ids and faces in every encoding", "[ply]") {
    const auto encoding =
        GENERATE(PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian);
    TempDir dir("ply_roundtrip");

    const PlyContent points = sample_points();
    write_ply(dir / "points.ply", points, encoding);
    const PlyContent p = read_ply(dir / "points.ply");
    CHECK(p.positions == points.positions); // exact: ascii uses the shortest exact float form
    CHECK(p.colors == points.colors);
    CHECK(p.instance_ids == points.instance_ids);
    CHECK(p.faces.empty());

    const PlyContent mesh = sample_mesh();
    write_ply(dir / "mesh.ply", mesh, encoding);
    const PlyContent m = read_ply(dir / "mesh.ply");
    CHECK(m.positions == mesh.positions);
    CHECK(m.colors == mesh.colors);
    CHECK(m.instance_ids.empty());
    CHECK(m.faces == mesh.faces);
}

TEST_CASE("PLY without colours reads back with no colours", "[ply]") {
    TempDir dir("ply_nocolor");
    PlyContent c;
    c.positions = {{1, 2, 3}};
    write_ply(dir / "a.ply", c);
    const PlyContent r = read_ply(dir / "a.ply");
    CHECK(r.positions == c.positions);
    CHECK(r.colors.empty());
}

TEST_CASE("hand-written ascii PLY with extra properties, extra elements and a quad face", "[ply]") {
    TempDir dir("ply_ascii");
    write_file(dir / "a.ply", "ply\r\n"
                              "format ascii 1.0\n"
                              "comment made by hand\n"
                              "obj_info nothing\n"
                              "element vertex 4\n"
                              "property char flag\n"
                              "property float x\n"
                              "property float y\n"
                              "property float z\n"
                              "property double confidence\n"
                              "property uchar red\n"
                              "property uchar green\n"
                              "property uchar blue\n"
                              "property uchar alpha\n"
                              "property list uchar float uv\n"
                              "property ushort objectId\n"
                              "element material 1\n"
                              "property list int int ids\n"
                              "property float shine\n"
                              "element face 2\n"
                              "property uchar flags\n"
                              "property list uchar float tex\n"
                              "property list uchar int vertex_indices\n"
                              "end_header\n"
                              "-1 0 0 0 0.5 10 20 30 255 2 0.1 0.2 7\n"
                              "1 1 0 0 0.5 11 21 31 255 0 7\n"
                              "0 1 1 +0 0.5 12 22 32 255 1 0.5 8\n"
                              "0 0 1 2.5e-1 0.5 13 23 33 255 0 8\n"
                              "3 1 2 3 0.5\n"
                              "1 0 4 0 1 2 3\n"
                              "2 2 0 0 3 1 2 3\n"
                              "trailing garbage is ignored\n");
    const PlyContent c = read_ply(dir / "a.ply");
    REQUIRE(c.positions.size() == 4);
    CHECK(c.positions[1] == glm::vec3(1, 0, 0));
    CHECK(c.positions[3] == glm::vec3(0, 1, 0.25f));
    CHECK(c.colors[2] == Rgb8(12, 22, 32));
    CHECK(c.instance_ids == std::vector<int32_t>{7, 7, 8, 8});
    // The quad is fanned around its first vertex.
    CHECK(c.faces == std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}, {1, 2, 3}});
}

TEST_CASE("float colours in 0..1 are scaled to 8 bits", "[ply]") {
    TempDir dir("ply_floatcolor");
    write_file(dir / "a.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                              "property float x\nproperty float y\nproperty float z\n"
                              "property float red\nproperty float green\nproperty float blue\n"
                              "end_header\n"
                              "0 0 0 0 0.5 1\n1 1 1 1 1 1\n2 2 2 0.2 2.0 -1\n");
    const PlyContent c = read_ply(dir / "a.ply");
    REQUIRE(c.colors.size() == 3);
    CHECK(c.colors[0] == Rgb8(0, 128, 255));
    CHECK(c.colors[1] == Rgb8(255, 255, 255));
    CHECK(c.colors[2] == Rgb8(51, 255, 0)); // out-of-range values are clamped
}

TEST_CASE("double coordinates and every scalar type are read or skipped in binary", "[ply]") {
    const auto order = GENERATE(std::endian::little, std::endian::big);
    TempDir dir("ply_types");
    std::string header = std::string("ply\nformat ") +
                         (order == std::endian::little ? "binary_little_endian" : "binary_big_endian") +
                         " 1.0\nelement vertex 2\n";
    const char* skipped[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                             "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
    for (const char* type : skipped)
        header += std::string("property ") + type + " skip_" + type + "\n";
    header += "property double x\nproperty double y\nproperty double z\nproperty uint16 instance_id\n"
              "element face 1\nproperty int vertex_count_is_not_this\nproperty list int uint vertex_index\n"
              "end_header\n";
    Bytes b(order);
    for (int v = 0; v < 2; ++v) {
        b.put<int8_t>(-1).put<uint8_t>(2).put<int16_t>(-3).put<uint16_t>(4).put<int32_t>(-5).put<uint32_t>(6);
        b.put<float>(7.5f).put<double>(8.5);
        b.put<int8_t>(-1).put<uint8_t>(2).put<int16_t>(-3).put<uint16_t>(4).put<int32_t>(-5).put<uint32_t>(6);
        b.put<float>(7.5f).put<double>(8.5);
        b.put<double>(1.0 + v).put<double>(0.125).put<double>(-1e6).put<uint16_t>(
            static_cast<uint16_t>(40 + v));
    }
    b.put<int32_t>(99).put<int32_t>(3).put<uint32_t>(1).put<uint32_t>(0).put<uint32_t>(1);
    write_file(dir / "a.ply", header + b.str());

    const PlyContent c = read_ply(dir / "a.ply");
    CHECK(c.positions == std::vector<glm::vec3>{{1.0f, 0.125f, -1e6f}, {2.0f, 0.125f, -1e6f}});
    CHECK(c.colors.empty());
    CHECK(c.instance_ids == std::vector<int32_t>{40, 41});
    CHECK(c.faces == std::vector<glm::uvec3>{{1, 0, 1}});
}

TEST_CASE("double coordinates in ascii keep float precision", "[ply]") {
    TempDir dir("ply_double");
    write_file(dir / "a.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                              "property double x\nproperty double y\nproperty double z\nend_header\n"
                              "0.1234567890123 -98765.4321 1e-3\n");
    const PlyContent c = read_ply(dir / "a.ply");
    REQUIRE(c.positions.size() == 1);
    CHECK(c.positions[0].x == Approx(0.1234567890123f));
    CHECK(c.positions[0].y == Approx(-98765.4321f));
    CHECK(c.positions[0].z == Approx(0.001f));
}
