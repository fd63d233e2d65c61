#pragma once
// The scene model every module shares: coloured points, an optional triangle mesh, and the
// Object Lookup Table (OLT). Coordinates are metres, +z up (ScanNet axis-aligned frame).
#include "scene/box.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sg {

using Rgb8 = glm::u8vec3;

struct PointCloud {
    std::vector<glm::vec3> positions;
    std::vector<Rgb8> colors; // same length as positions
    [[nodiscard]] size_t size() const { return positions.size(); }
    [[nodiscard]] bool empty() const { return positions.empty(); }
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<Rgb8> colors; // per vertex, same length as positions
    std::vector<glm::uvec3> faces;
    [[nodiscard]] bool empty() const { return faces.empty(); }
};

struct Object {
    int id = -1;
    std::string label;
    Box box;
    std::vector<uint32_t> point_indices; // into Scene::points; empty when unknown (boxes-only OLT)
    // A detector's confidence in this box (OLT field "score"), or one derived from the order a detector
    // listed its boxes in (score_by_listing_order); none for annotated boxes.
    std::optional<float> score = std::nullopt;
    nlohmann::json extra = nlohmann::json::object(); // optional OLT fields kept verbatim for writers
};

struct Scene {
    std::string name;   // e.g. "scene0011_00" or the folder name
    std::string source; // path it was loaded from
    PointCloud points;
    std::optional<Mesh> mesh;
    std::vector<Object> objects;
    // What the loader accepted but the user must hear about (an unaligned ScanNet scan, annotated
    // objects the mesh lost), one sentence each; the loader also prints them to stderr.
    std::vector<std::string> load_warnings;

    [[nodiscard]] bool boxes_only() const { return points.empty() && (!mesh || mesh->empty()); }
    [[nodiscard]] const Object* find(int id) const {
        for (const auto& o : objects)
            if (o.id == id) return &o;
        return nullptr;
    }
    // Bounds of the geometry; of the object boxes for a boxes-only scene.
    [[nodiscard]] Box bounds() const;
    // Bytes held by the geometry and the object tables (for `seeground info`).
    [[nodiscard]] size_t memory_bytes() const;
};

} // namespace sg
