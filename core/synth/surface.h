#pragma once
// Placed models and what the scene files are made of: surface points with their true texture
// colours, and a vertex-coloured mesh.
#include "scene/box.h"
#include "scene/scene.h"
#include "synth/model.h"
#include "synth/rng.h"

#include <memory>
#include <optional>

namespace sg::synth {

struct Instance {
    std::shared_ptr<const Model> model;
    int yaw = 0;                                // quarter turns counter-clockwise about +z
    glm::vec3 origin{0.0f};                     // where the model's bottom centre goes
    std::vector<std::optional<glm::vec3>> tint; // per material: recolour (keeps the texture's shading)

    [[nodiscard]] glm::vec3 to_world(const glm::vec3& p) const;
    // Axis-aligned bounds of the placed triangles: exact for quarter-turn yaws.
    [[nodiscard]] Box box() const;
    [[nodiscard]] glm::vec3 color_at(const ObjTriangle& t, const glm::vec3& bary) const;
};

// Materials this transparent are left out of points and mesh: glass would read as a solid wall.
constexpr float kMinOpacity = 0.2f;

// Area-weighted surface samples, density in points per square metre; appends to `out`.
void sample_surface(const Instance& inst, double density_per_m2, Rng& rng, PointCloud& out);

struct BakeOptions {
    float max_textured_edge = 0.08f; // textured triangles are split so vertex colours follow the texture
    float cluster_cell = 0.0f;       // vertex clustering cell (metres); 0 = merge exact duplicates only
};
// Appends the instance as vertex-coloured triangles to `mesh`.
void bake_mesh(const Instance& inst, const BakeOptions& opt, Mesh& mesh);

// Total surface area (m²) of the non-transparent triangles.
double surface_area(const Instance& inst);

} // namespace sg::synth
