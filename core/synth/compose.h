#pragma once
// `seeground synth` end to end: a furnished room from a seed, as a scene folder (mesh.ply,
// points.ply, objects.json, meta.json, queries.jsonl). Same seed + same furniture package version
// -> byte-identical files: one seeded generator, ordered containers only, no clock.
#include "scene/scene.h"
#include "synth/layout.h"
#include "synth/surface.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace sg::synth {

struct SynthOptions {
    std::string room = "bedroom";
    uint64_t seed = 1;
    std::string scene_id; // default: synth_<room>_<seed>
    double density_per_cm2 = 1.0;
    double shell_density_scale = 1.0; // floor and walls at this fraction of the density (size budget)
    int min_points_per_object = 200;  // small things (a cup) still get a visible cluster
    std::vector<std::string> libraries{"blendswap-cc-0"};
    std::filesystem::path furniture_dir = "/usr/share/sweethome3d/furniture";
    int queries = 30;
    BakeOptions bake;
    std::string package_version; // of sweethome3d-furniture; filled by the command when empty
};

struct SynthScene {
    Scene scene;
    Room room;
    std::vector<Placed> items;
    nlohmann::ordered_json meta;
    std::vector<nlohmann::ordered_json> queries;
};

SynthScene compose_scene(const SynthOptions& opt, const std::vector<Library>& libs);

// Throws sg::Error when two object boxes interpenetrate (the composer's invariant, checked again
// on the finished scene), naming both.
void check_no_interpenetration(const std::vector<Placed>& items);

// Writes the folder through write_scene_folder, then meta.json and queries.jsonl.
void write_synth_scene(const std::filesystem::path& dir, const SynthScene& s);

// `dpkg-query -W` version of a package, or "unknown" when dpkg does not know it.
std::string package_version(const std::string& package);

} // namespace sg::synth
