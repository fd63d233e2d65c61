#pragma once
// Wavefront OBJ and MTL parsing, as far as furniture models use them: v, vt, vn, f (polygons,
// negative indices, v/vt/vn forms), usemtl, mtllib, g/o groups; newmtl, Kd, d/Tr, map_Kd.
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sg::synth {

struct ObjTriangle {
    std::array<uint32_t, 3> v{};
    std::array<int32_t, 3> vt{-1, -1, -1}; // -1: no texture coordinate
    int32_t material = -1;                 // index into ObjData::material_names; -1 before any usemtl
    int32_t group = 0;                     // index into ObjData::groups
};

struct ObjData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    size_t normal_count = 0; // normals are parsed for index checks only: shading is not our business
    std::vector<ObjTriangle> triangles;
    std::vector<std::string> material_names; // in order of first usemtl
    std::vector<std::string> mtllibs;
    std::vector<std::string> groups{"default"};
};

struct MtlMaterial {
    std::string name;
    glm::vec3 kd{0.8f};
    float opacity = 1.0f;
    std::string map_kd; // relative path, empty when untextured
};

// Both throw sg::Error "<name>:<line>: ..." on malformed numbers and out-of-range indices.
ObjData parse_obj(const std::string& text, const std::string& name);
std::vector<MtlMaterial> parse_mtl(const std::string& text, const std::string& name);

} // namespace sg::synth
