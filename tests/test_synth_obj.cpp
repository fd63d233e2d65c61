#include "synth/model.h"
#include "synth/obj_mtl.h"
#include "synth/surface.h"
#include "synth_test_files.h"
#include "util/error.h"

#include <catch2/catch.hpp>

using namespace sg::synth;

TEST_CASE("obj: polygons, negative indices, v/vt/vn forms, materials and groups", "[synth][obj]") {
    const std::string text =
        "# test\nmtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\n"
        "g body\nusemtl red\nf 1/1/1 2/2/1 3/1/1 4/2/1\n"
        "o lid\nusemtl blue\nf -4//1 -3//1 -2//1\nusemtl red\nf 1 2 \\\n 4\n";
    const ObjData o = parse_obj(text, "t.obj");
    CHECK(o.positions.size() == 4);
    CHECK(o.normal_count == 1);
    REQUIRE(o.triangles.size() == 4); // quad -> 2, triangle, continued line
    CHECK(o.triangles[0].v == std::array<uint32_t, 3>{0, 1, 2});
    CHECK(o.triangles[1].v == std::array<uint32_t, 3>{0, 2, 3});
    CHECK(o.triangles[0].vt == std::array<int32_t, 3>{0, 1, 0});
    CHECK(o.triangles[2].v == std::array<uint32_t, 3>{0, 1, 2});
    CHECK(o.triangles[2].vt[0] == -1);
    CHECK(o.material_names == std::vector<std::string>{"red", "blue"});
    CHECK(o.triangles[2].material == 1);
    CHECK(o.triangles[3].material == 0);
    CHECK(o.groups == std::vector<std::string>{"default", "body", "lid"});
    CHECK(o.triangles[2].group == 2);
    CHECK(o.mtllibs == std::vector<std::string>{"a.mtl"});
}

TEST_CASE("obj: malformed input names the file and line", "[synth][obj]") {
    CHECK_THROWS_WITH(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "m.obj"),
                      Catch::Contains("m.obj:4") && Catch::Contains("out of range"));
    CHECK_THROWS_WITH(parse_obj("v 0 zero 0\n", "m.obj"),
                      Catch::Contains("m.obj:1") && Catch::Contains("bad number"));
    CHECK_THROWS_WITH(parse_obj("v 0 0 0\n", "m.obj"), Catch::Contains("no faces"));
}

TEST_CASE("mtl: Kd, d, Tr, map_Kd with options and spaces", "[synth][mtl]") {
    const auto m = parse_mtl("newmtl a\nKd 0.5 0.25 1\nd 0.5\nmap_Kd -s 1 1 1 -clamp on my tex.png\n"
                             "newmtl b\nTr 0.9\nKd 2 2 2\n",
                             "t.mtl");
    REQUIRE(m.size() == 2);
    CHECK(m[0].kd == glm::vec3(0.5f, 0.25f, 1.0f));
    CHECK(m[0].opacity == Approx(0.5f));
    CHECK(m[0].map_kd == "my tex.png");
    CHECK(m[1].opacity == Approx(0.1f));
    CHECK(m[1].kd == glm::vec3(1.0f)); // clamped
    CHECK_THROWS_WITH(parse_mtl("Kd 1 1 1\n", "x.mtl"),
                      Catch::Contains("x.mtl:1") && Catch::Contains("before newmtl"));
}

TEST_CASE("model: scaled to the catalog size in the +z-up frame with the front facing -y", "[synth][model]") {
    // A wedge: the OBJ front (+z) is tall, the back low; after conversion the tall side must face -y.
    const std::string obj = "mtllib w.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv -1 3 1\nv 1 3 1\n"
                            "usemtl m\nf 1 2 3 4\nf 4 3 6 5\nf 1 4 5\nf 2 6 3\nf 1 5 6 2\n";
    auto read = [&](const std::string& path) -> std::vector<uint8_t> {
        std::string s = path == "lib/w/w.obj" ? obj : path == "lib/w/w.mtl" ? "newmtl m\nKd 1 0 0\n" : "";
        if (s.empty()) throw sg::Error(path, "no such entry");
        return {s.begin(), s.end()};
    };
    const Model m = build_model("lib/w/w.obj", read, {0.5f, 0.4f, 1.2f}, std::nullopt);
    const Instance inst{std::make_shared<const Model>(m), 0, glm::vec3(0), {}};
    const sg::Box b = inst.box();
    CHECK(b.min().x == Approx(-0.25f));
    CHECK(b.max().y == Approx(0.2f));
    CHECK(b.min().z == Approx(0.0f).margin(1e-6));
    CHECK(b.max().z == Approx(1.2f));
    for (size_t i = 0; i < m.positions.size(); ++i)
        if (m.positions[i].z > 1.0f) CHECK(m.positions[i].y == Approx(-0.2f)); // tall edge at the front
    // A quarter turn: the footprint swaps and the front faces +x.
    const Instance turned{inst.model, 1, glm::vec3(2, 3, 0), {}};
    CHECK(turned.box().size.x == Approx(0.4f));
    CHECK(turned.box().center.x == Approx(2.0f));
    CHECK_THROWS_WITH(build_model("lib/w/missing.obj", read, {1, 1, 1}, std::nullopt),
                      Catch::Contains("missing.obj"));
}

TEST_CASE("textures: sampled colours reach points and baked vertices, corrupt texture is an error",
          "[synth][model]") {
    const std::string obj = synth_test::box_obj("m.mtl", "t");
    const std::string ppm = synth_test::tiny_ppm();
    std::string tex = ppm;
    auto read = [&](const std::string& path) -> std::vector<uint8_t> {
        const std::string s = path == "m/m.obj"     ? obj
                              : path == "m/m.mtl"   ? "newmtl t\nmap_Kd C:\\author\\tex.ppm\n"
                              : path == "m/tex.ppm" ? tex
                                                    : "";
        if (s.empty()) throw sg::Error(path, "no such entry");
        return {s.begin(), s.end()};
    };
    const Model m = build_model("m/m.obj", read, {1, 1, 1}, std::nullopt);
    REQUIRE(m.materials[0].texture); // found by file name beside the OBJ despite the author's path
    Instance inst{std::make_shared<const Model>(m), 0, glm::vec3(0), {}};
    sg::PointCloud pts;
    Rng rng(7);
    sample_surface(inst, 2000.0, rng, pts);
    CHECK(pts.size() > 8000); // 6 m² at 2000 / m²
    CHECK(pts.size() < 16000);
    bool red = false, blue = false;
    for (const auto& c : pts.colors) {
        red |= c == sg::Rgb8(255, 0, 0);
        blue |= c == sg::Rgb8(0, 0, 255);
    }
    CHECK((red && blue));
    sg::Mesh mesh;
    bake_mesh(inst, BakeOptions{0.1f, 0.0f}, mesh);
    CHECK(mesh.faces.size() >= 12 * 100);        // 1 m faces split at 10 cm
    tex = "\x89PNG\r\n\x1a\n-not-really-a-png-"; // damaged image
    CHECK_THROWS_WITH(build_model("m/m.obj", read, {1, 1, 1}, std::nullopt), Catch::Contains("tex.ppm"));
}

TEST_CASE("obj: degenerate two-corner faces are ignored, as Sweet Home 3D does", "[synth][obj]") {
    const ObjData o = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n", "d.obj");
    CHECK(o.triangles.size() == 1);
}
