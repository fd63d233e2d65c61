#pragma once
// A Sweet Home 3D furniture library (.sh3f): its catalog entries and the archive their models live in.
#include "synth/properties.h"
#include "synth/zip_reader.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg::synth {

struct CatalogEntry {
    int index = 0;    // N of the name#N keys
    std::string id;   // id#N, e.g. "Blend Swap CC-0#bed1"
    std::string name; // name#N, e.g. "Bedside table"
    std::string category;
    std::vector<std::string> tags;
    std::string creator;
    glm::vec3 size_cm{0.0f}; // width (x), depth, height, as the catalog states them
    float elevation_cm = 0.0f;
    std::optional<float> drop_on_top_cm; // height where items dropped on it rest, when not the top
    std::string model;                   // archive entry of the OBJ, without the leading '/'
    bool door_or_window = false;
    std::optional<glm::mat3> model_rotation; // applied to the raw model before scaling to size
};

struct Library {
    std::string key;     // file stem in lower case: "blendswap-cc-0"
    std::string name;    // name=
    std::string version; // version=
    std::string license; // license=
    std::filesystem::path path;
    std::shared_ptr<ZipReader> archive;
    std::vector<CatalogEntry> entries; // in catalog order (by N)
};

// Entries from a parsed PluginFurnitureCatalog.properties; entries missing name/model/size are skipped
// with a warning on stderr naming them, since one bad entry must not cost the whole library.
std::vector<CatalogEntry> catalog_entries(const Properties& props, const std::string& context);

Library open_library(const std::filesystem::path& sh3f);

// Libraries in dir whose key is in `keys` (all when empty), sorted by key. Throws when dir is missing,
// with the install hint, or when a requested key is not there.
std::vector<Library> open_libraries(const std::filesystem::path& dir, const std::vector<std::string>& keys);

std::string library_key(const std::filesystem::path& sh3f);

// The model licence: the "Released under" line of the model folder's licence file when there is one,
// else the library licence.
std::string model_license(const Library& lib, const CatalogEntry& e);

} // namespace sg::synth
