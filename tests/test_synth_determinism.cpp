#include "synth/catalog.h"
#include "synth/compose.h"
#include "synth/piece_source.h"
#include "synth_test_files.h"
#include "test_skip.h"
#include "util/error.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace sg::synth;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
fs::path scratch(const std::string& name) {
    const fs::path p = fs::path(SG_BINARY_DIR) / "test_synth" / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}
SynthOptions tiny_options(uint64_t seed) {
    SynthOptions o;
    o.room = "bedroom";
    o.seed = seed;
    o.scene_id = "tiny_bedroom";
    o.density_per_cm2 = 0.01;
    o.min_points_per_object = 50;
    o.libraries = {"tiny"};
    o.package_version = "test";
    return o;
}
} // namespace

TEST_CASE("same seed gives byte-identical scene files, another seed another scene", "[synth][determinism]") {
    const fs::path lib_dir = scratch("lib");
    synth_test::write_tiny_library(lib_dir);
    const auto libs = open_libraries(lib_dir, {"tiny"});
    const fs::path out = scratch("out");
    write_synth_scene(out / "a", compose_scene(tiny_options(42), libs));
    write_synth_scene(out / "b", compose_scene(tiny_options(42), libs));
    write_synth_scene(out / "c", compose_scene(tiny_options(43), libs));
    for (const char* f : {"mesh.ply", "points.ply", "objects.json", "meta.json", "queries.jsonl"}) {
        INFO(f);
        REQUIRE(fs::exists(out / "a" / f));
        CHECK(slurp(out / "a" / f) == slurp(out / "b" / f));
    }
    CHECK(slurp(out / "a" / "points.ply") != slurp(out / "c" / "points.ply"));
    CHECK_FALSE(fs::exists(out / "a.partial"));
    // A folder that is not a scene is never replaced (it would be deleted).
    synth_test::write_bytes(out / "keep" / "notes.txt", {'x'});
    CHECK_THROWS_WITH(write_synth_scene(out / "keep", compose_scene(tiny_options(42), libs)),
                      Catch::Contains("refusing"));
    CHECK(fs::exists(out / "keep" / "notes.txt"));
}

TEST_CASE("a tiny library makes a complete bedroom: objects, points per object, no overlaps",
          "[synth][compose]") {
    const fs::path lib_dir = scratch("lib2");
    synth_test::write_tiny_library(lib_dir);
    const auto libs = open_libraries(lib_dir, {});
    const SynthScene s = compose_scene(tiny_options(7), libs);
    CHECK(s.scene.objects.size() >= 8);
    CHECK_NOTHROW(check_no_interpenetration(s.items));
    bool has_bed = false;
    for (const auto& o : s.scene.objects) {
        has_bed |= o.label == "bed";
        CHECK(o.point_indices.size() >= 35); // 50 expected; the count per triangle is stochastically rounded
        CHECK(o.extra.contains("color_name"));
        for (uint32_t i : o.point_indices)
            CHECK(o.box.contains(s.scene.points.positions[i] * 0.9999f + o.box.center * 0.0001f));
        if (o.label != "door" && o.label != "window") CHECK(o.extra["model"] != "Broken chair");
    }
    CHECK(has_bed);
    // The library has a window: the openings use it, resized to the hole; the door stays procedural.
    for (const auto& o : s.scene.objects) {
        if (o.label == "window")
            CHECK_THAT(o.extra["model"].get<std::string>(), Catch::StartsWith("Window (resized"));
        if (o.label == "door") CHECK(o.extra["model"] == "procedural door");
    }
    const sg::Box b = s.scene.bounds();
    CHECK(b.min().z == Approx(0.0f).margin(1e-4));
    CHECK(b.max().z == Approx(2.6f).margin(1e-4));
    CHECK(!s.queries.empty());
    // Every query's box is its target's box.
    for (const auto& q : s.queries) {
        const auto* t = s.scene.find(q["target_id"].get<int>());
        REQUIRE(t);
        CHECK(q["gt_box"][0].get<float>() == t->box.center.x);
    }
}

TEST_CASE("missing package and unknown library give actionable errors", "[synth][errors]") {
    CHECK_THROWS_WITH(open_libraries("/nonexistent/sweethome3d/furniture", {}),
                      Catch::Contains("apt-get install sweethome3d-furniture"));
    const fs::path lib_dir = scratch("lib3");
    synth_test::write_tiny_library(lib_dir);
    CHECK_THROWS_WITH(open_libraries(lib_dir, {"blendswap-cc-0"}), Catch::Contains("blendswap-cc-0"));
    synth_test::write_bytes(lib_dir / "corrupt.sh3f", std::vector<uint8_t>(64, 1));
    CHECK_THROWS_WITH(open_libraries(lib_dir, {"corrupt"}),
                      Catch::Contains("corrupt.sh3f") && Catch::Contains("not a ZIP"));
}

TEST_CASE("a model that fails to load is skipped with a warning naming it", "[synth][errors]") {
    const fs::path lib_dir = scratch("lib4");
    synth_test::write_tiny_library(lib_dir);
    const auto libs = open_libraries(lib_dir, {"tiny"});
    PieceSource src(libs);
    Rng rng(1);
    for (int i = 0; i < 6; ++i) {
        auto p = src.pick("chair", rng);
        REQUIRE(p);
        CHECK(p->model_name == "Chair");
    }
    REQUIRE(src.warnings().size() == 1);
    CHECK_THAT(*src.warnings().begin(), Catch::Contains("Broken chair") && Catch::Contains("out of range"));
}

TEST_CASE("the real furniture package, when installed, composes every room type", "[synth][package]") {
    const fs::path dir = "/usr/share/sweethome3d/furniture";
    if (!fs::exists(dir / "BlendSwap-CC-0.sh3f")) SG_SKIP_TEST("sweethome3d-furniture is not installed");
    const auto libs = open_libraries(dir, {"blendswap-cc-0"});
    for (const char* room : {"bedroom", "living", "kitchen", "office", "meeting", "bathroom"}) {
        INFO(room);
        SynthOptions o;
        o.room = room;
        o.seed = 5;
        o.density_per_cm2 = 0.005;
        o.min_points_per_object = 20;
        const SynthScene s = compose_scene(o, libs);
        int furniture = 0;
        for (const auto& ob : s.scene.objects)
            furniture += ob.label != "door" && ob.label != "window";
        CHECK(furniture >= 10);
        CHECK(furniture <= 30);
        CHECK(s.queries.size() >= 10);
    }
}
