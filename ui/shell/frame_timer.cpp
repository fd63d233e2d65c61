#include "shell/frame_timer.h"

#include "util/json_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace sg::ui {

bool FrameTimer::frame() {
    const auto now = std::chrono::steady_clock::now();
    if (started_) ms_.push_back(std::chrono::duration<double, std::milli>(now - last_).count());
    started_ = true;
    last_ = now;
    return int(ms_.size()) >= wanted_;
}

void FrameTimer::write(const std::filesystem::path& file) const {
    std::vector<double> sorted = ms_;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    nlohmann::json j = {{"frames", ms_.size()},
                        {"median_ms", median},
                        {"min_ms", sorted.empty() ? 0.0 : sorted.front()},
                        {"max_ms", sorted.empty() ? 0.0 : sorted.back()},
                        {"fps", median > 0.0 ? 1000.0 / median : 0.0},
                        {"frame_ms", ms_}};
    write_text_atomic(file, j.dump(1) + "\n");
}

} // namespace sg::ui
