// Smoke test of the desktop inspector: the scripted tour (scripts/gui-tour.json: open the default scene,
// run a query, compare strategies, open a results file, light theme with help) runs under xvfb-run
// through the real binary. It checks that the screenshots are not blank (pixel variance, overall and in
// the panel that matters) and that the expected windows were submitted, from the app's window log.
// Skips cleanly where xvfb-run is missing.
#include "cli_runner.h"
#include "image/image.h"
#include "test_skip.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

using namespace sg;
namespace fs = std::filesystem;

namespace {
struct Region {
    float x0, y0, x1, y1; // fractions of the image
};

// Standard deviation of luminance: a blank or single-colour frame is close to 0.
double luminance_stddev(const ImageRgb& img, Region r = {0, 0, 1, 1}) {
    double sum = 0, sum2 = 0;
    size_t n = 0;
    for (int y = int(r.y0 * img.height); y < int(r.y1 * img.height); ++y)
        for (int x = int(r.x0 * img.width); x < int(r.x1 * img.width); ++x) {
            const uint8_t* p = img.at(x, y);
            const double l = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
            sum += l;
            sum2 += l * l;
            ++n;
        }
    const double mean = sum / double(n);
    return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

size_t distinct_colours(const ImageRgb& img) {
    std::set<uint32_t> c;
    for (size_t i = 0; i + 2 < img.pixels.size(); i += 3 * 7) // a sample is enough
        c.insert(uint32_t(img.pixels[i]) << 16 | uint32_t(img.pixels[i + 1]) << 8 | img.pixels[i + 2]);
    return c.size();
}

std::set<std::string> windows_of(const nlohmann::json& log, const std::string& file) {
    for (const auto& s : log["screenshots"])
        if (s["file"] == file) return s["windows"].get<std::set<std::string>>();
    return {};
}
} // namespace

TEST_CASE("gui smoke: the scripted tour draws every panel and non-blank screenshots", "[gui][smoke]") {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
        SG_SKIP_TEST("xvfb-run is not installed (apt-get install xvfb xauth)");
    const fs::path out = fs::path(SG_BINARY_DIR) / "gui_smoke";
    fs::remove_all(out);
    fs::create_directories(out);
    const std::string cmd =
        test::gui_child_sanitizer_env() + "timeout 120 xvfb-run -a -s '-screen 0 1600x1000x24' '" +
        std::string(SG_SEEGROUND_EXE) + "' gui --timeout 100 --script '" + std::string(SG_SOURCE_DIR) +
        "/scripts/gui-tour.json' --screenshots '" + out.string() + "' --window-log '" +
        (out / "windows.json").string() + "' > '" + (out / "output.txt").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    INFO("command: " << cmd << "\n(see " << (out / "output.txt").string() << ")");
    REQUIRE(rc == 0);

    std::ifstream in(out / "windows.json");
    REQUIRE(in);
    const auto log = nlohmann::json::parse(in);
    CHECK(log["errors"].empty());

    // file -> windows that must have drawn in that frame, and the region that must show content
    const std::vector<std::tuple<std::string, std::set<std::string>, Region>> expected = {
        {"01-scene.png",
         {"Scene", "Query", "3D view", "Grounding view", "Transcript"},
         {0.2f, 0.08f, 0.6f, 0.6f}},
        {"02-grounding.png",
         {"Scene", "Query", "3D view", "Grounding view", "Transcript"},
         {0.62f, 0.1f, 1.0f, 0.6f}},
        {"03-compare.png", {"Compare", "3D view", "Transcript", "Query"}, {0.2f, 0.06f, 1.0f, 0.3f}},
        {"04-results.png",
         {"Results", "Grounding view", "3D view", "Query", "Transcript"},
         {0.0f, 0.1f, 0.4f, 0.5f}},
        {"05-help-light.png", {"Help", "Scene", "3D view"}, {0.3f, 0.25f, 0.7f, 0.75f}},
        {"08-compare-tile.png", {"Compare", "Compare tile"}, {0.25f, 0.1f, 0.75f, 0.85f}},
    };
    for (const auto& [file, windows, region] : expected) {
        INFO(file);
        const ImageRgb img = read_png(out / file);
        CHECK(img.width == 1600);
        CHECK(img.height == 1000);
        CHECK(luminance_stddev(img) > 15.0);
        CHECK(luminance_stddev(img, region) > 15.0);
        CHECK(distinct_colours(img) > 200);
        const auto drawn = windows_of(log, file);
        for (const auto& w : windows) {
            INFO("window " << w);
            CHECK(drawn.count(w) == 1);
        }
    }
    // Export writes figures through core's composer: every strategy in one row at the width asked.
    const ImageRgb grid = read_png(out / "06-export-compare-grid.png");
    CHECK(grid.width == 1500);
    CHECK(luminance_stddev(grid) > 15.0);
    // And the 3D view from its camera on screen, at 1200 px wide with the 4:3 view asked for plus its legend.
    const ImageRgb view = read_png(out / "07-export-3d-view.png");
    CHECK(view.width == 1200);
    CHECK(view.height > 880);
    CHECK(view.height < 1200);
    CHECK(luminance_stddev(view) > 15.0);
}
