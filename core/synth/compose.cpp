#include "synth/compose.h"

#include "scene/io.h"
#include "synth/color_name.h"
#include "synth/queries.h"
#include "synth/room_plans.h"
#include "synth/shell.h"
#include "util/error.h"
#include "util/json_file.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

namespace sg::synth {

namespace fs = std::filesystem;

namespace {
constexpr int kMinPieces = 10;

nlohmann::ordered_json meta_json(const SynthOptions& opt, const std::string& id, const SynthScene& s,
                                 const std::vector<Library>& libs, const std::set<std::string>& warnings) {
    nlohmann::ordered_json m;
    m["generator"] = "seeground synth";
    m["scene_id"] = id;
    m["room_type"] = s.room.type;
    m["seed"] = opt.seed;
    auto cm = [](float v) { return std::round(double(v) * 100.0) / 100.0; }; // no float noise in the file
    m["room"] = {{"width", cm(s.room.width)}, {"depth", cm(s.room.depth)}, {"height", cm(s.room.height)}};
    m["furniture_package"] = {{"name", "sweethome3d-furniture"}, {"version", opt.package_version}};
    m["libraries"] = nlohmann::ordered_json::array();
    for (const auto& l : libs)
        m["libraries"].push_back(
            {{"key", l.key}, {"name", l.name}, {"version", l.version}, {"license", l.license}});
    m["density_pts_per_cm2"] = opt.density_per_cm2;
    m["shell_density_scale"] = opt.shell_density_scale;
    m["min_points_per_object"] = opt.min_points_per_object;
    m["mesh"] = {{"max_textured_edge_m", opt.bake.max_textured_edge},
                 {"cluster_cell_m", opt.bake.cluster_cell}};
    const auto& sc = s.scene;
    m["counts"] = {{"points", sc.points.size()},
                   {"mesh_vertices", sc.mesh ? sc.mesh->positions.size() : 0},
                   {"mesh_faces", sc.mesh ? sc.mesh->faces.size() : 0},
                   {"objects", sc.objects.size()},
                   {"queries", s.queries.size()}};
    // One entry per model, in catalog-id order, with the objects made from it.
    std::map<std::string, nlohmann::ordered_json> models;
    for (const auto& it : s.items) {
        const auto& p = it.piece;
        const std::string key = p.library + "|" + (p.catalog_id.empty() ? p.model_name : p.catalog_id);
        auto& e = models[key];
        if (e.is_null()) {
            e["model"] = p.model_name;
            e["catalog_id"] = p.catalog_id;
            e["library"] = p.library;
            e["creator"] = p.creator;
            e["license"] = p.license;
            e["objects"] = nlohmann::ordered_json::array();
        }
        e["objects"].push_back(it.id);
    }
    m["models"] = nlohmann::ordered_json::array();
    for (auto& [k, e] : models)
        m["models"].push_back(e);
    m["warnings"] = warnings;
    return m;
}
} // namespace

void check_no_interpenetration(const std::vector<Placed>& items) {
    for (size_t i = 0; i < items.size(); ++i)
        for (size_t j = i + 1; j < items.size(); ++j)
            if (boxes_overlap(items[i].box, items[j].box))
                throw Error("synth", "pieces interpenetrate: " + std::to_string(items[i].id) + " (" +
                                         items[i].piece.label + ") and " + std::to_string(items[j].id) +
                                         " (" + items[j].piece.label + ")");
}

SynthScene compose_scene(const SynthOptions& opt, const std::vector<Library>& libs) {
    const std::string id =
        opt.scene_id.empty() ? "synth_" + opt.room + "_" + std::to_string(opt.seed) : opt.scene_id;
    Rng root(opt.seed);
    Rng room_rng = root.fork(1), shell_rng = root.fork(2), furnish_rng = root.fork(3),
        sample_rng = root.fork(4), query_rng = root.fork(5);
    SynthScene out;
    out.room = make_room(opt.room, room_rng);
    PieceSource src(libs);

    // A plan can come up short when the room is cramped; retry with other draws, keep the fullest.
    std::optional<Layout> best;
    int best_count = -1;
    for (uint64_t attempt = 0; attempt < 6 && best_count < kMinPieces; ++attempt) {
        Layout layout(out.room);
        Rng srng = shell_rng.fork(attempt), frng = furnish_rng.fork(attempt);
        place_openings(layout, srng, &src);
        const int n = furnish(layout, src, frng);
        if (n > best_count) best.emplace(layout), best_count = n;
    }
    if (best_count < 5)
        throw Error("synth " + id, "could only place " + std::to_string(best_count) +
                                       " pieces: the libraries lack furniture for a " + opt.room);
    if (best_count < kMinPieces)
        std::cerr << "warning: " << id << ": only " << best_count << " pieces fit the room\n";
    out.items = best->items();
    check_no_interpenetration(out.items);

    Scene& sc = out.scene;
    sc.name = id;
    sc.mesh = Mesh{};
    const double density = opt.density_per_cm2 * 1e4;
    Rng shell_paint = shell_rng.fork(99);
    for (const auto& inst : shell_instances(out.room, shell_paint)) {
        sample_surface(inst, density * opt.shell_density_scale, sample_rng, sc.points);
        bake_mesh(inst, opt.bake, *sc.mesh);
    }
    std::vector<QueryObject> qobjs;
    for (const auto& it : out.items) {
        const Instance inst = it.instance();
        const double area = surface_area(inst);
        const double d = std::max(density, area > 0 ? double(opt.min_points_per_object) / area : 0.0);
        const size_t first = sc.points.size();
        Rng prng = sample_rng.fork(uint64_t(it.id) + 1);
        sample_surface(inst, d, prng, sc.points);
        bake_mesh(inst, opt.bake, *sc.mesh);
        const DominantColor color = dominant_color(inst, opt.seed * 1000003ull + uint64_t(it.id));
        Object o;
        o.id = it.id;
        o.label = it.piece.label;
        o.box = it.box;
        for (size_t i = first; i < sc.points.size(); ++i)
            o.point_indices.push_back(uint32_t(i));
        o.extra["color_name"] = color.name;
        o.extra["model"] = it.piece.model_name;
        o.extra["library"] = it.piece.library;
        sc.objects.push_back(o);
        qobjs.push_back({it.id, it.piece.label, it.box, it.yaw, it.support, color.name, color.share});
    }
    out.queries = generate_queries(id, qobjs, opt.queries, query_rng);
    out.meta = meta_json(opt, id, out, libs, src.warnings());
    return out;
}

void write_synth_scene(const fs::path& dir, const SynthScene& s) {
    // Replacing means deleting: only ever an empty folder or one this command wrote before.
    if (fs::exists(dir) && (!fs::is_directory(dir) || (!fs::is_empty(dir) && !fs::exists(dir / "meta.json"))))
        throw Error(dir.string(), "exists and is not a synth scene folder; refusing to replace it");
    // Everything goes to a sibling folder first, so a failure never leaves a half-written scene.
    const fs::path tmp = dir.string() + ".partial";
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    write_scene_folder(tmp, s.scene);
    write_text_atomic(tmp / "meta.json", s.meta.dump(2) + "\n");
    std::string lines;
    for (const auto& q : s.queries)
        lines += q.dump() + "\n";
    write_text_atomic(tmp / "queries.jsonl", lines);
    fs::remove_all(dir);
    fs::rename(tmp, dir);
}

std::string package_version(const std::string& package) {
    const std::string cmd = "dpkg-query -W -f='${Version}' " + package + " 2>/dev/null";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return "unknown";
    std::string v;
    char buf[128];
    while (size_t n = fread(buf, 1, sizeof buf, p))
        v.append(buf, n);
    const int rc = pclose(p);
    return rc == 0 && !v.empty() ? v : "unknown";
}

} // namespace sg::synth
