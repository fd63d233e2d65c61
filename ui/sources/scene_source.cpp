#include "sources/scene_source.h"

#include "scene/io.h"
#include "util/error.h"
#include "util/json_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace sg::ui {

namespace fs = std::filesystem;

std::string default_scene_path(const fs::path& data_dir) {
    const fs::path scenes = data_dir / "scenes";
    std::error_code ec;
    if (data_dir.empty()) return kProceduralPath;
    try {
        if (std::ifstream(scenes / "index.json")) {
            const auto index = read_json_file(scenes / "index.json");
            const fs::path first = scenes / index.at("scenes").at(0).at("path").get<std::string>();
            if (fs::is_directory(first, ec)) return first.string();
        }
    } catch (const std::exception&) {
        // an unreadable index: fall back to the folders themselves
    }
    if (fs::is_directory(scenes, ec)) {
        std::vector<fs::path> dirs;
        for (const auto& e : fs::directory_iterator(scenes, ec))
            if (e.is_directory() && fs::exists(e.path() / "queries.jsonl")) dirs.push_back(e.path());
        std::sort(dirs.begin(), dirs.end());
        if (!dirs.empty()) return dirs.front().string();
    }
    return kProceduralPath;
}

std::vector<std::string> push_recent(std::vector<std::string> recent, const std::string& path, size_t limit) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > limit) recent.resize(limit);
    return recent;
}

std::vector<std::string> read_recent(const fs::path& file) {
    std::vector<std::string> out;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

void write_recent(const fs::path& file, const std::vector<std::string>& recent) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    std::ofstream out(file, std::ios::trunc);
    for (const auto& p : recent)
        out << p << '\n';
}

} // namespace sg::ui
