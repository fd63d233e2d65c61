#include "scene/describe.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Contains;

namespace {
Scene labelled_scene() {
    Scene s;
    s.name = "demo";
    s.source = "/data/demo";
    s.points.positions = {{0, 0, 0}, {2, 4, 1}};
    s.points.colors = {{0, 0, 0}, {0, 0, 0}};
    for (const char* label : {"table", "chair", "chair", "bed", "chair", "table"}) {
        Object o;
        o.id = static_cast<int>(s.objects.size());
        o.label = label;
        s.objects.push_back(o);
    }
    return s;
}
} // namespace

TEST_CASE("describe_scene lists counts, bounds and labels by frequency", "[scene][describe]") {
    const std::string text = describe_scene(labelled_scene());
    CHECK_THAT(text, Contains("name:    demo") && Contains("source:  /data/demo") && Contains("points:  2") &&
                         Contains("mesh:    none") && Contains("objects: 6"));
    CHECK_THAT(text, Contains("min (0.00, 0.00, 0.00), max (2.00, 4.00, 1.00), size (2.00, 4.00, 1.00)"));
    CHECK_THAT(text, Contains("  3  chair\n  2  table\n  1  bed\n"));
    CHECK_THAT(text, Contains("memory:  0.00 MB"));
}

TEST_CASE("describe_scene_json carries the same facts", "[scene][describe]") {
    const auto j = describe_scene_json(labelled_scene());
    CHECK(j["points"] == 2);
    CHECK(j["objects"] == 6);
    CHECK(j["mesh"].is_null());
    CHECK(j["labels"][0]["label"] == "chair");
    CHECK(j["labels"][0]["count"] == 3);
    CHECK(j["labels"][2]["label"] == "bed");
    CHECK(j["bounds"]["size"][1] == 4.0);
    CHECK(j["memory_bytes"].get<size_t>() == labelled_scene().memory_bytes());
}
