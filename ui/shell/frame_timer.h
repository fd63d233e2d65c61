#pragma once
// Frame times of the inspector's main loop, for the script step "measure_fps" (bench/run_bench.sh
// checks the frames-per-second target of issue [perf] with it): the time between consecutive calls of
// frame(), one per loop iteration, written as JSON when enough frames were seen.
#include <chrono>
#include <filesystem>
#include <vector>

namespace sg::ui {

class FrameTimer {
  public:
    explicit FrameTimer(int frames) : wanted_(frames) {}
    // Once per frame; true once `frames` intervals have been measured.
    bool frame();
    // {"frames", "median_ms", "min_ms", "max_ms", "fps" (1000 / median), "frame_ms": [...]}.
    void write(const std::filesystem::path& file) const;

  private:
    int wanted_;
    std::vector<double> ms_;
    std::chrono::steady_clock::time_point last_{};
    bool started_ = false;
};

} // namespace sg::ui
