#include "scene/io.h"
#include "scene_test_files.h"
#include "test_skip.h"

#include <catch2/catch.hpp>

using namespace sg;
using sg::test::TempDir;
using sg::test::write_file;

namespace {

Scene two_object_scene() {
    Scene s;
    s.name = "made_up";
    s.points.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {5, 5, 1}, {6, 5, 1}, {9, 9, 9}};
    s.points.colors = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {13, 14, 15}, {16, 17, 18}};
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    mesh.faces = {{0, 1, 2}};
    s.mesh = mesh;
    Object chair;
    chair.id = 3;
    chair.label = "chair";
    chair.box = Box::from_min_max({0, 0, 0}, {1, 1, 0});
    chair.point_indices = {0, 1, 2};
    chair.extra["source"] = "scan";
    chair.score = 0.75f;
    Object lamp;
    lamp.id = 11;
    lamp.label = "lamp";
    lamp.box = Box::from_min_max({5, 5, 1}, {6, 5, 1});
    lamp.point_indices = {3, 4};
    s.objects = {chair, lamp};
    return s;
}

} // namespace

TEST_CASE("scene folder round trip keeps geometry, objects and their points", "[scene][folder]") {
    TempDir dir("folder_roundtrip");
    const Scene original = two_object_scene();
    const fs::path folder = dir / "room";
    write_scene_folder(folder, original);
    CHECK(fs::exists(folder / "points.ply"));
    CHECK(fs::exists(folder / "mesh.ply"));
    CHECK(fs::exists(folder / "objects.json"));

    const Scene back = load_scene(folder);
    CHECK(back.name == "room");
    CHECK(back.source == folder.string());
    CHECK(back.points.positions == original.points.positions);
    CHECK(back.points.colors == original.points.colors);
    REQUIRE(back.mesh);
    CHECK(back.mesh->faces == original.mesh->faces);
    CHECK(back.mesh->colors == original.mesh->colors);
    REQUIRE(back.objects.size() == 2);
    for (size_t i = 0; i < 2; ++i) {
        CHECK(back.objects[i].id == original.objects[i].id);
        CHECK(back.objects[i].label == original.objects[i].label);
        CHECK(back.objects[i].point_indices == original.objects[i].point_indices);
        CHECK(back.objects[i].box.center == original.objects[i].box.center);
    }
    CHECK(back.objects[0].extra["source"] == "scan");
    CHECK(back.objects[0].score == 0.75f);
    CHECK_FALSE(back.objects[1].score);

    // Writing a mesh-less scene over it must not leave the old mesh behind.
    Scene no_mesh = original;
    no_mesh.mesh.reset();
    write_scene_folder(folder, no_mesh);
    CHECK_FALSE(load_scene(folder).mesh);
}

TEST_CASE("scene folder without instance ids takes object points from the boxes", "[scene][folder]") {
    TempDir dir("folder_boxes");
    PlyContent ply;
    ply.positions = {{0, 0, 0}, {0.5f, 0.5f, 0.5f}, {2, 2, 2}, {3, 3, 3}};
    write_ply(dir / "points.ply", ply);
    write_file(dir / "objects.json",
               R"([{"bbox_id": 4, "target": "box", "bbox_3d": [0.25,0.25,0.25,0.5,0.5,0.5]},
                                         {"bbox_id": 8, "target": "far", "bbox_3d": [3,3,3,0,0,0]}])");
    const Scene scene = read_scene_folder(dir.path());
    REQUIRE(scene.objects.size() == 2);
    CHECK(scene.objects[0].point_indices == std::vector<uint32_t>{0, 1}); // faces of the box count as inside
    CHECK(scene.objects[1].point_indices == std::vector<uint32_t>{3});
    CHECK(scene.points.colors.size() == 4); // colourless points get a default colour
}

TEST_CASE("a bare PLY becomes a scene with objects from its instance ids", "[scene][ply]") {
    TempDir dir("bare_ply");
    PlyContent ply;
    ply.positions = {{0, 0, 0}, {2, 1, 0}, {5, 5, 5}, {7, 7, 7}};
    ply.colors = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}};
    ply.instance_ids = {12, 12, -1, 4};
    write_ply(dir / "cloud.ply", ply);
    const Scene scene = load_scene(dir / "cloud.ply");
    CHECK(scene.name == "cloud");
    CHECK(scene.source == (dir / "cloud.ply").string());
    CHECK(scene.points.size() == 4);
    CHECK_FALSE(scene.mesh);
    REQUIRE(scene.objects.size() == 2);
    const Object* twelve = scene.find(12);
    REQUIRE(twelve);
    CHECK(twelve->label == "object_12");
    CHECK(twelve->point_indices == std::vector<uint32_t>{0, 1});
    CHECK(twelve->box.center == glm::vec3(1, 0.5f, 0));
    CHECK(twelve->box.size == glm::vec3(2, 1, 0));
}

TEST_CASE("a bare PLY with faces is loaded as a mesh", "[scene][ply]") {
    TempDir dir("bare_mesh");
    PlyContent ply;
    ply.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    ply.faces = {{0, 1, 2}};
    write_ply(dir / "tri.ply", ply, PlyEncoding::Ascii);
    const Scene scene = load_scene(dir / "tri.ply");
    REQUIRE(scene.mesh);
    CHECK(scene.mesh->faces.size() == 1);
    CHECK(scene.points.size() == 3);
}

TEST_CASE("a bare OLT JSON is a boxes-only scene", "[scene][olt]") {
    TempDir dir("bare_olt");
    write_file(dir / "scene0011_00.json", R"([{"bbox_id": 2, "target": "sofa", "bbox_3d": [1,2,3,4,5,6]}])");
    const Scene scene = load_scene(dir / "scene0011_00.json");
    CHECK(scene.name == "scene0011_00");
    CHECK(scene.source == (dir / "scene0011_00.json").string());
    CHECK(scene.boxes_only());
    REQUIRE(scene.objects.size() == 1);
    CHECK(scene.objects[0].label == "sofa");
}

TEST_CASE("the shipped scene0000_00 loads with its points and objects", "[scene][data]") {
    const fs::path folder = sg::test::shared_datasets() / "scenes" / "scene0000_00";
    if (!fs::exists(folder / "points.ply")) SG_SKIP_TEST(folder.string() << " is not present");
    const Scene scene = load_scene(folder);
    CHECK(scene.name == "scene0000_00");
    CHECK(scene.points.size() == 40684);
    REQUIRE(scene.objects.size() == 26);
    // The folder has no instance ids, so membership comes from the boxes; each box holds points.
    for (const auto& o : scene.objects) {
        INFO("object " << o.id << " " << o.label);
        CHECK(o.point_indices.size() >= 100);
    }
}
