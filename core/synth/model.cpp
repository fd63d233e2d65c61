#include "synth/model.h"

#include "util/error.h"

#include <filesystem>
#include <limits>
#include <map>

namespace sg::synth {

namespace {
std::string sibling(const std::string& of, const std::string& name) {
    const auto dir = std::filesystem::path(of).parent_path();
    std::string n = name;
    for (auto& c : n)
        if (c == '\\') c = '/'; // models exported on Windows
    return (dir / n).lexically_normal().generic_string();
}
} // namespace

Model build_model(const std::string& obj_path, const FileSource& read, const glm::vec3& size_m,
                  const std::optional<glm::mat3>& rotation) {
    const auto obj_bytes = read(obj_path);
    ObjData obj = parse_obj(std::string(obj_bytes.begin(), obj_bytes.end()), obj_path);

    std::map<std::string, MtlMaterial> mtl;
    for (const auto& lib : obj.mtllibs) {
        const std::string path = sibling(obj_path, lib);
        const auto bytes = read(path);
        for (auto& m : parse_mtl(std::string(bytes.begin(), bytes.end()), path)) {
            if (!m.map_kd.empty()) m.map_kd = sibling(path, m.map_kd);
            mtl.emplace(m.name, m); // the first definition wins, as in most OBJ readers
        }
    }

    Model model;
    std::map<std::string, std::shared_ptr<const Texture>> textures;
    for (const auto& name : obj.material_names) {
        Material m;
        m.name = name;
        if (auto it = mtl.find(name); it != mtl.end()) {
            m.kd = it->second.kd;
            m.opacity = it->second.opacity;
            if (const auto& tex = it->second.map_kd; !tex.empty()) {
                auto& slot = textures[tex];
                if (!slot) {
                    // Some exporters wrote absolute paths of the author's disk: try the file name beside
                    // the MTL; a texture that is truly absent leaves the diffuse colour, as in Sweet Home 3D.
                    std::optional<std::vector<uint8_t>> bytes;
                    std::string used = tex;
                    for (int attempt = 0; attempt < 2 && !bytes; ++attempt) {
                        if (attempt == 1)
                            used = sibling(obj_path, std::filesystem::path(tex).filename().string());
                        try {
                            bytes = read(used);
                        } catch (const Error&) {
                        }
                    }
                    if (bytes) slot = std::make_shared<const Texture>(decode_texture(*bytes, used));
                }
                m.texture = slot;
            }
        }
        model.materials.push_back(m);
    }
    // Faces before the first usemtl get OBJ's default material.
    const int32_t fallback = int32_t(model.materials.size());
    bool fallback_used = false;
    for (auto& t : obj.triangles)
        if (t.material < 0) {
            t.material = fallback;
            fallback_used = true;
        }
    if (fallback_used) model.materials.push_back(Material{"(default)", glm::vec3(0.8f), 1.0f, nullptr});

    // Bounds over the vertices the faces use, after the catalog rotation, as Sweet Home 3D measures.
    std::vector<glm::vec3> p = obj.positions;
    if (rotation)
        for (auto& v : p)
            v = *rotation * v;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const auto& t : obj.triangles)
        for (uint32_t v : t.v) {
            lo = glm::min(lo, p[v]);
            hi = glm::max(hi, p[v]);
        }
    const glm::vec3 extent = hi - lo;
    // OBJ (x, y up, z front) -> ours (x, -z, y); a flat axis keeps its thickness 0.
    const glm::vec3 obj_size(size_m.x, size_m.z, size_m.y); // in OBJ axes: width, height, depth
    const glm::vec3 scale(extent.x > 0 ? obj_size.x / extent.x : 0.0f,
                          extent.y > 0 ? obj_size.y / extent.y : 0.0f,
                          extent.z > 0 ? obj_size.z / extent.z : 0.0f);
    const glm::vec3 mid = (lo + hi) * 0.5f;
    model.positions.reserve(p.size());
    for (const auto& v : p) {
        const glm::vec3 s = (v - mid) * scale; // centred, metres, OBJ axes
        model.positions.emplace_back(s.x, -s.z, s.y + obj_size.y * 0.5f);
    }
    model.uvs = std::move(obj.uvs);
    model.triangles = std::move(obj.triangles);
    model.size = size_m;
    return model;
}

Model load_model(const Library& lib, const CatalogEntry& e, std::optional<glm::vec3> size_cm) {
    const glm::vec3 cm = size_cm.value_or(e.size_cm);
    auto read = [&lib](const std::string& path) { return lib.archive->read(path); };
    Model m = build_model(e.model, read, cm / 100.0f, e.model_rotation);
    m.name = e.name;
    return m;
}

Model box_model(const std::string& name, const std::vector<ColoredBox>& parts) {
    Model m;
    m.name = name;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    // Quads of a box as corner bit patterns (x, y, z bits): the six faces.
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& part : parts) {
        const int32_t mat = int32_t(m.materials.size());
        m.materials.push_back(Material{name + ":" + std::to_string(mat), part.color, 1.0f, nullptr});
        const uint32_t base = uint32_t(m.positions.size());
        for (int c = 0; c < 8; ++c)
            m.positions.emplace_back(c & 4 ? part.hi.x : part.lo.x, c & 2 ? part.hi.y : part.lo.y,
                                     c & 1 ? part.hi.z : part.lo.z);
        for (const auto& f : faces)
            for (int tri = 0; tri < 2; ++tri) {
                ObjTriangle t;
                t.v = {base + uint32_t(f[0]), base + uint32_t(f[1 + tri]), base + uint32_t(f[2 + tri])};
                t.material = mat;
                m.triangles.push_back(t);
            }
        lo = glm::min(lo, part.lo);
        hi = glm::max(hi, part.hi);
    }
    // Same frame as catalog models: footprint centred on the origin, bottom at z = 0.
    const glm::vec3 shift(-(lo.x + hi.x) * 0.5f, -(lo.y + hi.y) * 0.5f, -lo.z);
    for (auto& p : m.positions)
        p += shift;
    m.size = hi - lo;
    return m;
}

} // namespace sg::synth
