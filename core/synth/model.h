#pragma once
// A furniture model ready to place: triangles in the model's own frame in metres, +z up, the front
// facing -y, the footprint centred on the origin and the bottom at z = 0 (Sweet Home 3D models are
// y-up with the front facing +z; they are scaled to the catalog size, as Sweet Home 3D does).
#include "synth/catalog.h"
#include "synth/obj_mtl.h"
#include "synth/texture.h"

#include <functional>
#include <memory>
#include <optional>

namespace sg::synth {

struct Material {
    std::string name;
    glm::vec3 kd{0.8f};
    float opacity = 1.0f;
    std::shared_ptr<const Texture> texture; // null when untextured
    [[nodiscard]] glm::vec3 mean_color() const { return texture ? texture->mean : kd; }
};

struct Model {
    std::string name;  // catalog name, or the procedural part's name
    glm::vec3 size{0}; // metres: x width, y depth, z height
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    std::vector<ObjTriangle> triangles; // material always a valid index into materials
    std::vector<Material> materials;
};

// Reads the entry's OBJ, MTL and textures from the library archive. size_cm overrides the catalog
// size (a resized piece, as a Sweet Home 3D user would resize it). Throws sg::Error naming the file.
Model load_model(const Library& lib, const CatalogEntry& e, std::optional<glm::vec3> size_cm = std::nullopt);

// A model from OBJ content; `read` returns the bytes of a path relative to the archive root (MTL files
// and textures are named relative to the file that mentions them).
using FileSource = std::function<std::vector<uint8_t>(const std::string& path)>;
Model build_model(const std::string& obj_path, const FileSource& read, const glm::vec3& size_m,
                  const std::optional<glm::mat3>& rotation);

// A model made of coloured boxes, for pieces the catalog lacks (door, window, monitor).
struct ColoredBox {
    glm::vec3 lo, hi;
    glm::vec3 color;
};
Model box_model(const std::string& name, const std::vector<ColoredBox>& parts);

} // namespace sg::synth
