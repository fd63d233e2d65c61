#include "scene/scene_assembly.h"

#include <limits>

namespace sg {

namespace {
const Rgb8 kDefaultColor{200, 200, 200};
}

std::string folder_name(const fs::path& dir) {
    fs::path p = fs::absolute(dir).lexically_normal();
    if (!p.has_filename()) p = p.parent_path(); // a trailing slash leaves an empty filename
    return p.filename().string();
}

PointCloud point_cloud_from(const PlyContent& ply) {
    PointCloud cloud;
    cloud.positions = ply.positions;
    cloud.colors = ply.colors.empty() ? std::vector<Rgb8>(ply.positions.size(), kDefaultColor) : ply.colors;
    return cloud;
}

Mesh mesh_from(const PlyContent& ply) {
    Mesh mesh;
    mesh.positions = ply.positions;
    mesh.colors = ply.colors.empty() ? std::vector<Rgb8>(ply.positions.size(), kDefaultColor) : ply.colors;
    mesh.faces = ply.faces;
    return mesh;
}

Mesh mesh_from(PlyContent&& ply) {
    Mesh mesh;
    mesh.positions = ply.positions; // the points need them too
    mesh.colors = ply.colors.empty() ? std::vector<Rgb8>(ply.positions.size(), kDefaultColor) : ply.colors;
    mesh.faces = std::move(ply.faces);
    return mesh;
}

std::map<int32_t, std::vector<uint32_t>> indices_by_instance(const std::vector<int32_t>& instance_ids) {
    std::map<int32_t, std::vector<uint32_t>> groups;
    for (size_t i = 0; i < instance_ids.size(); ++i)
        if (instance_ids[i] >= 0) groups[instance_ids[i]].push_back(static_cast<uint32_t>(i));
    return groups;
}

std::vector<uint32_t> indices_inside(const std::vector<glm::vec3>& positions, const Box& box) {
    // A box stored as centre + size does not reproduce its min/max bit for bit, so the points that
    // defined its faces would fall outside by a rounding error; 0.1 mm of slack keeps them in.
    const Box padded{box.center, box.size + glm::vec3(2e-4f)};
    std::vector<uint32_t> inside;
    for (size_t i = 0; i < positions.size(); ++i)
        if (padded.contains(positions[i])) inside.push_back(static_cast<uint32_t>(i));
    return inside;
}

Box bounds_of(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (uint32_t i : indices) {
        lo = glm::min(lo, positions[i]);
        hi = glm::max(hi, positions[i]);
    }
    return Box::from_min_max(lo, hi);
}

} // namespace sg
