#pragma once
// Error-type tags a researcher gives failure cases, kept next to the results as <results>.tags.json
// so the results file itself is never rewritten. Categories follow the paper's error analysis:
// Rel (relation misread), Cls (wrong class), View (viewpoint / occlusion), Loc (localisation / box).
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace sg::ui {

enum class ErrorTag { Rel, Cls, View, Loc };
inline constexpr std::array<ErrorTag, 4> kAllTags = {ErrorTag::Rel, ErrorTag::Cls, ErrorTag::View,
                                                     ErrorTag::Loc};
const char* to_string(ErrorTag tag);
std::optional<ErrorTag> parse_error_tag(const std::string& name); // "Rel" | "Cls" | "View" | "Loc"
const char* describe(ErrorTag tag);                               // one line for tooltips

std::filesystem::path tags_path_for(const std::filesystem::path& results);

class TagStore {
  public:
    TagStore() = default;
    // Reads path when it exists (an absent file is an empty store); throws sg::Error when it is corrupt.
    explicit TagStore(std::filesystem::path path);

    [[nodiscard]] std::optional<ErrorTag> get(const std::string& query_id) const;
    // Sets (or clears, with nullopt) and saves at once, atomically, so a crash loses no tagging work.
    void set(const std::string& query_id, std::optional<ErrorTag> tag);
    [[nodiscard]] const std::map<std::string, ErrorTag>& all() const { return tags_; }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  private:
    void save() const;
    std::filesystem::path path_;
    std::map<std::string, ErrorTag> tags_;
};

} // namespace sg::ui
