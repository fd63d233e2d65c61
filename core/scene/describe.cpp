#include "scene/describe.h"

#include "util/terminal_text.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace sg {

namespace {

struct LabelCount {
    std::string label;
    size_t count;
};

// Most frequent first, ties by name, so the listing is stable from run to run.
std::vector<LabelCount> label_counts(const Scene& scene) {
    std::map<std::string, size_t> counts;
    for (const auto& o : scene.objects)
        ++counts[o.label];
    std::vector<LabelCount> out;
    for (const auto& [label, count] : counts)
        out.push_back({label, count});
    std::stable_sort(out.begin(), out.end(),
                     [](const LabelCount& a, const LabelCount& b) { return a.count > b.count; });
    return out;
}

std::string format_vec(const glm::vec3& v) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
    return buffer;
}

nlohmann::json vec_json(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

double megabytes(size_t bytes) {
    return static_cast<double>(bytes) / (1024.0 * 1024.0);
}

} // namespace

std::string describe_scene(const Scene& scene) {
    const Box b = scene.bounds();
    std::string out;
    // Names and labels come from files and paths: escaped, so a label cannot drive the terminal, and a
    // NUL in one cannot cut the listing short.
    out += "name:    " + printable(scene.name) + "\n";
    out += "source:  " + printable(scene.source) + "\n";
    out += "points:  " + std::to_string(scene.points.size()) + "\n";
    if (scene.mesh)
        out += "mesh:    " + std::to_string(scene.mesh->positions.size()) + " vertices, " +
               std::to_string(scene.mesh->faces.size()) + " faces\n";
    else
        out += "mesh:    none\n";
    out +=
        "objects: " + std::to_string(scene.objects.size()) + (scene.boxes_only() ? " (boxes only)\n" : "\n");
    out += "bounds:  min " + format_vec(b.min()) + ", max " + format_vec(b.max()) + ", size " +
           format_vec(b.size) + "\n";
    const auto labels = label_counts(scene);
    out += "labels:  " + std::to_string(labels.size()) + (labels.empty() ? "\n" : " distinct\n");
    for (const auto& l : labels)
        out += "  " + std::to_string(l.count) + "  " + printable(l.label) + "\n";
    char memory[64];
    std::snprintf(memory, sizeof memory, "memory:  %.2f MB\n", megabytes(scene.memory_bytes()));
    out += memory;
    for (const auto& w : scene.load_warnings)
        out += "warning: " + w + "\n";
    return out;
}

nlohmann::json describe_scene_json(const Scene& scene) {
    const Box b = scene.bounds();
    nlohmann::json labels = nlohmann::json::array();
    for (const auto& l : label_counts(scene))
        labels.push_back({{"label", l.label}, {"count", l.count}});
    nlohmann::json mesh = nullptr;
    if (scene.mesh) mesh = {{"vertices", scene.mesh->positions.size()}, {"faces", scene.mesh->faces.size()}};
    return {
        {"name", scene.name},
        {"source", scene.source},
        {"points", scene.points.size()},
        {"mesh", mesh},
        {"objects", scene.objects.size()},
        {"boxes_only", scene.boxes_only()},
        {"bounds", {{"min", vec_json(b.min())}, {"max", vec_json(b.max())}, {"size", vec_json(b.size)}}},
        {"labels", labels},
        {"memory_bytes", scene.memory_bytes()},
        {"warnings", scene.load_warnings},
    };
}

} // namespace sg
