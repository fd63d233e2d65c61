#include "eval/scene_lookup.h"

#include "scene/io.h"
#include "scene/procedural.h"
#include "util/error.h"

namespace sg {

namespace fs = std::filesystem;

LoadedScene load_scene_source(const std::string& path, bool ranked) {
    LoadedScene out;
    out.path = path;
    if (path == kProceduralPath || path == std::string("procedural:procedural_room")) {
        out.scene = std::make_shared<const Scene>(make_procedural_room());
        out.path = kProceduralPath;
        out.bounds = out.scene->bounds();
        return out;
    }
    if (!fs::exists(path)) throw Error(path, "no such file or folder");
    Scene scene = load_scene(path);
    if (ranked) score_by_listing_order(scene.objects);
    out.scene = std::make_shared<const Scene>(std::move(scene));
    out.bounds = out.scene->bounds();
    const fs::path queries = fs::is_directory(path) ? fs::path(path) / "queries.jsonl" : fs::path();
    if (!queries.empty() && fs::exists(queries)) {
        try {
            out.queries = read_queries_jsonl(queries);
        } catch (const Error& e) {
            out.queries_error = e.what(); // the scene is still worth showing
        }
    }
    return out;
}

std::optional<std::string> find_scene(const std::string& id, const std::vector<fs::path>& roots) {
    if (id == "procedural_room") return std::string(kProceduralPath);
    std::error_code ec;
    for (const auto& root : roots) {
        if (root.empty()) continue;
        if (root.filename() == id && fs::exists(root, ec)) return root.string();
        for (const fs::path& p : {root / id, root / (id + ".json"), root / (id + ".ply")})
            if (fs::exists(p, ec)) return p.string();
    }
    return std::nullopt;
}

} // namespace sg
