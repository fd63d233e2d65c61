#include "sources/file_listing.h"

#include "util/error.h"

#include <algorithm>
#include <cctype>

namespace sg::ui {

namespace fs = std::filesystem;

bool is_scene_folder(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return false;
    for (const char* f : {"objects.json", "points.ply", "mesh.ply"})
        if (fs::exists(dir / f, ec)) return true;
    const std::string scan = dir.filename().string();
    return fs::exists(dir / (scan + "_vh_clean_2.ply"), ec);
}

bool is_results_folder(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "results.jsonl", ec);
}

std::vector<ListedEntry> list_folder(const fs::path& dir, const std::vector<std::string>& extensions) {
    std::error_code ec;
    fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw Error(dir.string(), "cannot list the folder: " + ec.message());
    std::vector<ListedEntry> dirs, files;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const fs::path p = it->path();
        const std::string name = p.filename().string();
        if (name.empty() || name[0] == '.') continue;
        ListedEntry e{name, p};
        if (it->is_directory(ec)) {
            e.directory = true;
            e.scene_folder = is_scene_folder(p);
            e.results_folder = is_results_folder(p);
            dirs.push_back(std::move(e));
            continue;
        }
        std::string ext = p.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        if (!extensions.empty() && std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
            continue;
        files.push_back(std::move(e));
    }
    auto by_name = [](const ListedEntry& a, const ListedEntry& b) { return a.name < b.name; };
    std::sort(dirs.begin(), dirs.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    dirs.insert(dirs.end(), std::make_move_iterator(files.begin()), std::make_move_iterator(files.end()));
    return dirs;
}

namespace {
std::vector<std::string> components(const std::string& path) {
    std::vector<std::string> out;
    for (const auto& c : fs::path(path).lexically_normal())
        if (!c.empty() && c != "/") out.push_back(c.string());
    if (!out.empty() && out.back().empty()) out.pop_back(); // a trailing slash
    return out;
}

std::string tail(const std::vector<std::string>& parts, size_t n, bool whole) {
    std::string s;
    for (size_t i = parts.size() - n; i < parts.size(); ++i)
        s.append(s.empty() ? "" : "/").append(parts[i]);
    return whole ? s : ".../" + s;
}
} // namespace

std::vector<std::string> distinguishing_tails(const std::vector<std::string>& paths) {
    std::vector<std::vector<std::string>> parts;
    for (const auto& p : paths)
        parts.push_back(components(p));
    auto suffix = [&](size_t i, size_t n) {
        const auto& v = parts[i];
        n = std::min(n, v.size());
        return std::vector<std::string>(v.end() - long(n), v.end());
    };
    std::vector<std::string> out;
    for (size_t i = 0; i < paths.size(); ++i) {
        if (parts[i].empty()) {
            out.push_back(paths[i]);
            continue;
        }
        size_t n = 1;
        for (; n < parts[i].size(); ++n) {
            bool unique = true;
            for (size_t j = 0; j < paths.size() && unique; ++j)
                if (j != i && paths[j] != paths[i] && suffix(j, n) == suffix(i, n)) unique = false;
            if (unique) break;
        }
        const bool whole = n >= parts[i].size();
        out.push_back(whole ? paths[i] : tail(parts[i], n, false));
    }
    return out;
}

} // namespace sg::ui
