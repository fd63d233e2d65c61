#include "synth/catalog.h"

#include "util/error.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

namespace sg::synth {

namespace {
std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::optional<float> number(const Properties& p, const std::string& key) {
    auto it = p.find(key);
    if (it == p.end()) return std::nullopt;
    try {
        size_t used = 0;
        const float v = std::stof(it->second, &used);
        if (trim(it->second.substr(used)).empty()) return v;
    } catch (...) {
    }
    return std::nullopt;
}

std::string text(const Properties& p, const std::string& key) {
    auto it = p.find(key);
    return it == p.end() ? std::string() : it->second;
}

std::string lower(std::string s) {
    for (auto& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
} // namespace

std::vector<CatalogEntry> catalog_entries(const Properties& props, const std::string& context) {
    // Collect the N of every name#N; std::map order would sort "10" before "2", so sort numerically.
    std::vector<int> indices;
    for (const auto& [k, v] : props)
        if (k.rfind("name#", 0) == 0) {
            try {
                indices.push_back(std::stoi(k.substr(5)));
            } catch (...) {
            }
        }
    std::sort(indices.begin(), indices.end());
    std::vector<CatalogEntry> out;
    for (int n : indices) {
        std::string s = "#"; // (built in two steps: GCC 12 warns falsely on "#" + to_string)
        s += std::to_string(n);
        CatalogEntry e;
        e.index = n;
        e.id = text(props, "id" + s);
        e.name = text(props, "name" + s);
        e.category = text(props, "category" + s);
        e.creator = text(props, "creator" + s);
        std::stringstream tags(text(props, "tags" + s));
        for (std::string t; std::getline(tags, t, ',');)
            if (!trim(t).empty()) e.tags.push_back(trim(t));
        e.model = text(props, "model" + s);
        if (!e.model.empty() && e.model[0] == '/') e.model = e.model.substr(1);
        const auto w = number(props, "width" + s), d = number(props, "depth" + s),
                   h = number(props, "height" + s);
        if (e.name.empty() || e.model.empty() || !w || !d || !h || *w <= 0 || *d <= 0 || *h <= 0) {
            std::cerr << "warning: " << context << ": catalog entry " << n << " ('" << e.name
                      << "') lacks a model or a size; skipped\n";
            continue;
        }
        e.size_cm = {*w, *d, *h};
        e.elevation_cm = number(props, "elevation" + s).value_or(0.0f);
        e.drop_on_top_cm = number(props, "dropOnTopElevation" + s);
        e.door_or_window = text(props, "doorOrWindow" + s) == "true";
        if (const auto r = text(props, "modelRotation" + s); !r.empty()) {
            std::stringstream ss(r);
            float m[9];
            int got = 0;
            while (got < 9 && ss >> m[got])
                ++got;
            if (got == 9) {
                // Rows of the catalog matrix; glm is column-major.
                glm::mat3 rot;
                for (int row = 0; row < 3; ++row)
                    for (int col = 0; col < 3; ++col)
                        rot[col][row] = m[row * 3 + col];
                e.model_rotation = rot;
            }
        }
        out.push_back(std::move(e));
    }
    return out;
}

std::string library_key(const std::filesystem::path& sh3f) {
    return lower(sh3f.stem().string());
}

Library open_library(const std::filesystem::path& sh3f) {
    Library lib;
    lib.path = sh3f;
    lib.key = library_key(sh3f);
    lib.archive = std::make_shared<ZipReader>(sh3f);
    const std::string props_name = "PluginFurnitureCatalog.properties";
    if (!lib.archive->contains(props_name))
        throw Error(sh3f.string(), "not a furniture library: no " + props_name);
    const auto props = parse_properties(lib.archive->read_text(props_name), sh3f.string() + "!" + props_name);
    lib.name = text(props, "name");
    lib.version = text(props, "version");
    lib.license = text(props, "license");
    lib.entries = catalog_entries(props, sh3f.string());
    if (lib.entries.empty()) throw Error(sh3f.string(), "the catalog lists no usable furniture");
    return lib;
}

std::vector<Library> open_libraries(const std::filesystem::path& dir, const std::vector<std::string>& keys) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir))
        throw Error(dir.string(), "furniture folder not found; install it with `apt-get install "
                                  "sweethome3d-furniture` or pass --furniture-dir");
    std::vector<fs::path> files;
    for (const auto& de : fs::directory_iterator(dir))
        if (de.is_regular_file() && lower(de.path().extension().string()) == ".sh3f")
            files.push_back(de.path());
    std::sort(files.begin(), files.end());
    std::vector<Library> libs;
    for (const auto& key : keys)
        if (std::none_of(files.begin(), files.end(),
                         [&](const fs::path& f) { return library_key(f) == lower(key); }))
            throw Error(dir.string(), "no furniture library '" + key + "' (expected " + key + ".sh3f)");
    for (const auto& f : files)
        if (keys.empty() || std::any_of(keys.begin(), keys.end(),
                                        [&](const std::string& k) { return lower(k) == library_key(f); }))
            libs.push_back(open_library(f));
    if (libs.empty())
        throw Error(dir.string(), "no .sh3f furniture library; install them with `apt-get install "
                                  "sweethome3d-furniture`");
    return libs;
}

std::string model_license(const Library& lib, const CatalogEntry& e) {
    const auto folder = std::filesystem::path(e.model).parent_path().generic_string();
    for (const char* file : {"BLENDSWAP_LICENSE.txt", "LICENSE.txt", "LICENSE.TXT"}) {
        const std::string entry = folder + "/" + file;
        if (!lib.archive->contains(entry)) continue;
        std::stringstream ss(lib.archive->read_text(entry));
        std::string line;
        while (std::getline(ss, line))
            if (trim(line) == "Released under" && std::getline(ss, line)) return trim(line);
    }
    return lib.license.empty() ? "unknown" : lib.license;
}

} // namespace sg::synth
