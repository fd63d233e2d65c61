#pragma once
// What the in-app file browser lists, and how recent paths are shown: kept free of widgets so tests
// can check them. A scene folder (what load_scene reads as a folder) opens rather than being entered.
#include <filesystem>
#include <string>
#include <vector>

namespace sg::ui {

struct ListedEntry {
    std::string name;
    std::filesystem::path path;
    bool directory = false;
    bool scene_folder = false;   // a project scene folder or a ScanNet scan folder
    bool results_folder = false; // holds results.jsonl (seeground eval --out)
};

[[nodiscard]] bool is_scene_folder(const std::filesystem::path& dir);
[[nodiscard]] bool is_results_folder(const std::filesystem::path& dir);

// Folders first, then files whose extension (lower case, with the dot) is one of `extensions` (all
// files when empty), each group by name; hidden entries are left out. Throws sg::Error naming the folder
// when it cannot be read.
std::vector<ListedEntry> list_folder(const std::filesystem::path& dir,
                                     const std::vector<std::string>& extensions);

// For each path the fewest trailing components that tell it apart from every other path of the list
// (at least the last one): ".../scans/scene0011_00" and ".../olt/scene0011_00.json" differ in their
// last component, two "objects.json" in their folders'. Same order as the input.
std::vector<std::string> distinguishing_tails(const std::vector<std::string>& paths);

} // namespace sg::ui
