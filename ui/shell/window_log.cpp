#include "shell/window_log.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace sg::ui {

void WindowLog::begin_frame(int frame) {
    if (!current_.empty() || frame_ > 0) frames_.push_back({frame_, current_});
    current_.clear();
    frame_ = frame;
}

void WindowLog::submitted(const std::string& window) {
    if (std::find(current_.begin(), current_.end(), window) == current_.end()) current_.push_back(window);
}

void WindowLog::screenshot(const std::string& file) {
    shots_.push_back({file, frame_, current_});
}

void WindowLog::error(const std::string& message) {
    errors_.push_back(message);
}

void WindowLog::note(const std::string& message) {
    notes_.push_back(message);
}

void WindowLog::write(const std::filesystem::path& path) const {
    if (path.empty()) return;
    nlohmann::json j;
    j["frames"] = nlohmann::json::array();
    auto frames = frames_;
    frames.push_back({frame_, current_});
    for (const auto& f : frames)
        j["frames"].push_back({{"frame", f.frame}, {"windows", f.windows}});
    j["screenshots"] = nlohmann::json::array();
    for (const auto& s : shots_)
        j["screenshots"].push_back({{"file", s.file}, {"frame", s.frame}, {"windows", s.windows}});
    j["errors"] = errors_;
    j["notes"] = notes_;
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream(path) << j.dump(1) << '\n';
}

} // namespace sg::ui
