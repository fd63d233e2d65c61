// The figure composer (core/figure): paper sizes, the grid that leaves no cell empty, views rendered
// at their size in the figure, and the inspector's export names.
#include "agent/offline_agent.h"
#include "figure/figure.h"
#include "panels/export.h"
#include "image/snapshot.h"
#include "scene/procedural.h"
#include "scene_test_files.h"
#include "util/error.h"

#include <catch2/catch.hpp>

#include <numeric>

using namespace sg;

namespace {
struct Grounded {
    Scene scene = make_procedural_room();
    GroundingOptions options;
    GroundingTrace trace;
    Grounded() {
        options.view_options.width = options.view_options.height = 200; // the agent's image: small
        OfflineAgent agent;
        auto renderer = make_renderer("cpu");
        trace =
            ground(scene, {"q", scene.name, "the blue chair at the table"}, agent, options, renderer.get());
    }
    [[nodiscard]] FigureCase figure_case(std::optional<int> truth) const {
        FigureCase c;
        c.scene = &scene;
        c.trace = &trace;
        c.truth_id = truth;
        c.options = options;
        return c;
    }
};

const Grounded& grounded() {
    static const Grounded g;
    return g;
}

bool is_white(const uint8_t* p) {
    return p[0] > 245 && p[1] > 245 && p[2] > 245;
}
} // namespace

TEST_CASE("figure widths: in, mm and px at a dpi, exact to the pixel", "[figure]") {
    CHECK(width_px(parse_figure_width("7in"), 300) == 2100);
    CHECK(width_px(parse_figure_width("3.5in"), 600) == 2100);
    CHECK(width_px(parse_figure_width("180mm"), 300) == 2126); // 2125.98
    CHECK(width_px(parse_figure_width("2400px"), 300) == 2400);
    CHECK(width_px(parse_figure_width("2400px"), 72) == 2400); // px ignore the dpi
    CHECK(width_pt(parse_figure_width("7in"), 300) == Approx(504.0));
    CHECK(width_pt(parse_figure_width("180mm"), 300) == Approx(510.236).margin(1e-3));
    CHECK(width_pt(parse_figure_width("2400px"), 300) == Approx(576.0));
}

TEST_CASE("figure widths: a bad unit, no unit, zero or a size past the limit is refused by name",
          "[figure]") {
    CHECK_THROWS_WITH(parse_figure_width("7cm"),
                      Catch::Contains("--width") && Catch::Contains("unknown unit 'cm'"));
    CHECK_THROWS_WITH(parse_figure_width("7"), Catch::Contains("no unit"));
    CHECK_THROWS_WITH(parse_figure_width("0in"), Catch::Contains("more than zero"));
    CHECK_THROWS_WITH(parse_figure_width("-2px"), Catch::Contains("more than zero"));
    CHECK_THROWS_WITH(parse_figure_width("px"), Catch::Contains("not a number"));
    CHECK_THROWS_WITH(parse_figure_width("1e999in"), Catch::Contains("not a number"));
    CHECK_THROWS_WITH(width_px(parse_figure_width("100in"), 300), Catch::Contains("64 to 12000 px"));
    CHECK_THROWS_WITH(check_dpi(0), Catch::Contains("--dpi"));
    CHECK_THROWS_WITH(check_dpi(5000), Catch::Contains("outside"));
}

TEST_CASE("figure grid: rows of cols, a shorter last row, never an empty cell", "[figure]") {
    CHECK(grid_row_counts(6, 3) == std::vector<int>{3, 3});
    CHECK(grid_row_counts(5, 3) == std::vector<int>{3, 2});
    CHECK(grid_row_counts(7, 3) == std::vector<int>{3, 3, 1});
    CHECK(grid_row_counts(2, 5) == std::vector<int>{2}); // more columns than cases: one row of them
    CHECK(grid_row_counts(1, 1) == std::vector<int>{1});
    CHECK(grid_row_counts(0, 3).empty());
    for (int n = 1; n <= 12; ++n)
        for (int cols = 1; cols <= 6; ++cols) {
            const auto rows = grid_row_counts(n, cols);
            CHECK(std::accumulate(rows.begin(), rows.end(), 0) == n);
            CHECK(std::all_of(rows.begin(), rows.end(), [&](int k) { return k >= 1 && k <= cols; }));
        }
}

TEST_CASE("figure: five cases in three columns, the last row spans the width with larger views", "[figure]") {
    const Grounded& g = grounded();
    test::TempDir dir("figure_grid");
    FigureOptions o;
    o.width = parse_figure_width("900px");
    o.dpi = 150;
    o.cols = 3;
    const std::vector<FigureCase> cases(5, g.figure_case(g.trace.predicted_id));
    auto renderer = make_renderer("cpu");
    const FigureInfo info = write_figure(dir / "grid.png", cases, o, *renderer);
    REQUIRE(info.row_counts == std::vector<int>{3, 2});
    REQUIRE(info.view_px.size() == 5);
    const ImageRgb img = read_png(dir / "grid.png");
    CHECK(img.width == 900);
    CHECK(img.height == info.height_px);
    // Views are rendered at their place's size: the last row's two are wider than the first three.
    CHECK(info.view_px[3].first > info.view_px[0].first * 3 / 2 - 4);
    CHECK(info.view_px[0].first * 3 + 2 * 12 <= 900);
    // The last row's second view reaches the right margin: no empty cell there.
    const int y = img.height - info.view_px[4].second / 2 - 60;
    int right = 0;
    for (int x = img.width - 1; x > img.width / 2; --x)
        if (!is_white(img.at(x, y))) {
            right = x;
            break;
        }
    CHECK(right > img.width - 12);
}

TEST_CASE("figure views are rendered at the figure's size, not resampled from the agent's image",
          "[figure]") {
    const Grounded& g = grounded();
    test::TempDir dir("figure_resolution");
    FigureOptions o;
    o.width = parse_figure_width("4in");
    o.dpi = 200; // 800 px: four times the agent's 200 px image
    o.cols = 1;
    o.panels = {FigurePanel::Raw}; // no markers or outlines over it: the render itself
    auto renderer = make_renderer("cpu");
    const FigureInfo info = write_figure(dir / "one.png", {g.figure_case(std::nullopt)}, o, *renderer);
    REQUIRE(info.view_px.size() == 1);
    const auto [w, h] = info.view_px[0];
    CHECK(w > 750);
    const ImageRgb img = read_png(dir / "one.png");
    CHECK(img.width == 800);
    // The view in the figure (at the outer margin, 2 pt) against a plain render at its size and against
    // the agent's image scaled up to it.
    const int margin = int(std::lround(2.0 * 200 / 72.0));
    ImageRgb shown(w, h);
    for (int y = 0; y < h; ++y)
        std::copy(img.at(margin, margin + y), img.at(margin, margin + y) + size_t(w) * 3, shown.at(0, y));
    Camera cam = g.trace.camera;
    cam.width = w;
    cam.height = h;
    RenderOptions ro = g.options.render_options;
    ro.point_px *= float(h) / float(g.trace.camera.height);
    const ImageRgb direct = renderer->render(g.scene, cam, ro).color;
    const double off_direct = compare_images(shown, direct).fraction_off;
    const double off_upscaled = compare_images(shown, resize(g.trace.raw_image, w, h)).fraction_off;
    // The figure samples each pixel 2 x 2 times, so edges differ a little from a plain render; the
    // agent's image scaled up differs wherever there is detail (measured: 0.55 % against 3.4 %).
    CHECK(off_direct < 0.015);
    CHECK(off_upscaled > 4 * off_direct);
}

TEST_CASE("figure overview: light or dark background, and a legend that can be left out", "[figure]") {
    const Grounded& g = grounded();
    test::TempDir dir("figure_overview");
    auto renderer = make_renderer("cpu");
    FigureOptions o;
    o.width = parse_figure_width("400px");
    o.dpi = 100;
    o.panels = {FigurePanel::Overview};
    const FigureInfo light = write_figure(dir / "light.png", {g.figure_case(1)}, o, *renderer);
    o.light_overview = false;
    write_figure(dir / "dark.png", {g.figure_case(1)}, o, *renderer);
    // The overview's top-left corner is background: white, or the inspector's dark grey.
    const int margin = int(std::lround(2.0 * 100 / 72.0));
    const ImageRgb light_png = read_png(dir / "light.png"), dark_png = read_png(dir / "dark.png");
    const uint8_t* l = light_png.at(margin + 2, margin + 2);
    const uint8_t* d = dark_png.at(margin + 2, margin + 2);
    CHECK(int(l[0]) + l[1] + l[2] > 740);
    CHECK(int(d[0]) + d[1] + d[2] < 200);
    o.legend = false;
    const FigureInfo bare = write_figure(dir / "bare.png", {g.figure_case(1)}, o, *renderer);
    CHECK(bare.height_px < light.height_px);
}

TEST_CASE("figure: bad requests are errors that say what to change", "[figure]") {
    const Grounded& g = grounded();
    test::TempDir dir("figure_bad");
    auto renderer = make_renderer("cpu");
    FigureOptions o;
    CHECK_THROWS_WITH(write_figure(dir / "x.png", {}, o, *renderer), Catch::Contains("no case"));
    CHECK_THROWS_WITH(write_figure(dir / "x.jpg", {g.figure_case(1)}, o, *renderer),
                      Catch::Contains("unknown figure format '.jpg'"));
    o.width = parse_figure_width("100px");
    o.cols = 6;
    CHECK_THROWS_WITH(write_figure(dir / "x.png", std::vector<FigureCase>(6, g.figure_case(1)), o, *renderer),
                      Catch::Contains("too narrow"));
    GroundingTrace unrendered = g.trace;
    unrendered.prompted_image = {};
    FigureCase c = g.figure_case(1);
    c.trace = &unrendered;
    o = FigureOptions{};
    CHECK_THROWS_WITH(write_figure(dir / "x.png", {c}, o, *renderer), Catch::Contains("without rendering"));
}

TEST_CASE("inspector export: <scene>_<query hash>_<what>.<ext>, numbered instead of overwriting",
          "[figure][gui]") {
    const Grounded& g = grounded();
    test::TempDir dir("figure_export");
    ui::AppState app;
    app.scene.scene = std::make_shared<const Scene>(g.scene);
    app.trace = std::make_shared<const GroundingTrace>(g.trace);
    ui::ExportRequest r;
    r.folder = dir.path();
    r.width = "600px";
    r.dpi = 150;
    const auto first = ui::export_file_name(app, r);
    CHECK(first.filename().string().rfind(g.scene.name + "_", 0) == 0);
    CHECK(first.filename().string().find("_grounding.png") != std::string::npos);
    CHECK_THAT(ui::export_to(app, r), Catch::Contains("(600x"));
    CHECK(std::filesystem::exists(first));
    const auto second = ui::export_file_name(app, r);
    CHECK(second != first);
    CHECK(second.filename().string().find("_grounding_2.png") != std::string::npos);
    ui::export_to(app, r);
    CHECK(std::filesystem::exists(second));
    CHECK(read_png(first).width == 600);
    r.format = FigureFormat::Pdf;
    CHECK(ui::export_file_name(app, r).extension() == ".pdf");
    r.what = ui::ExportWhat::Compare;
    CHECK_THROWS_WITH(ui::export_to(app, r), Catch::Contains("Compare strategies first"));
}
