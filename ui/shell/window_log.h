#pragma once
// A record of which windows the inspector submitted in each frame, written as JSON for the smoke test:
// it asserts that the panels really drew, not only that the screenshots have pixels.
#include <filesystem>
#include <string>
#include <vector>

namespace sg::ui {

class WindowLog {
  public:
    void begin_frame(int frame);
    void submitted(const std::string& window);
    void screenshot(const std::string& file); // taken of the frame being recorded
    void error(const std::string& message);
    void note(const std::string& message);
    [[nodiscard]] const std::vector<std::string>& current() const { return current_; }
    [[nodiscard]] bool has_errors() const { return !errors_.empty(); }
    void write(const std::filesystem::path& path) const; // no-op for an empty path

  private:
    struct Frame {
        int frame = 0;
        std::vector<std::string> windows;
    };
    struct Shot {
        std::string file;
        int frame = 0;
        std::vector<std::string> windows;
    };
    std::vector<Frame> frames_;
    std::vector<std::string> current_;
    int frame_ = 0;
    std::vector<Shot> shots_;
    std::vector<std::string> errors_, notes_;
};

} // namespace sg::ui
