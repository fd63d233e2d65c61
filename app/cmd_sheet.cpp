// seeground sheet SCENES... -o sheet.png: one captioned view per scene, for overviews and figures.
#include "commands.h"
#include "options.h"
#include "prompt/contact_sheet.h"
#include "render/renderer.h"
#include "scene/io.h"

#include <algorithm>
#include <cstdio>

namespace sg::app {

namespace {
// A wardrobe in a corner hides the room from that corner: take the corner that sees farthest (median depth
// of a small probe render).
int least_blocked_corner(Renderer& renderer, const Scene& s, ViewStrategy strategy, ViewOptions v,
                         const RenderOptions& render) {
    v.width = v.height = 96;
    int best = 0;
    float best_depth = -1.0f;
    for (int k = 0; k < 4; ++k) {
        v.corner = k;
        auto d = renderer.render(s, static_camera(strategy, s.bounds(), v), render).depth.meters;
        std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
        if (d[d.size() / 2] > best_depth) {
            best_depth = d[d.size() / 2];
            best = k;
        }
    }
    return best;
}
} // namespace

int cmd_sheet(const Argv& argv) {
    const Args a(argv, kFlagNames);
    if (a.flag("help")) {
        std::printf(
            "usage: seeground sheet SCENE... -o sheet.png [--view V] [--columns N] [--tile-width W]\n\n"
            "A folder that holds scene folders stands for all of them (e.g. data/scenes).\n\n%s",
            kRenderHelp.c_str());
        return 0;
    }
    a.allow_only(names({kRenderOptionNames}, {"o", "out", "view", "corner", "columns", "tile-width"}));
    const auto out = a.get("o") ? a.get("o") : a.get("out");
    if (!out || a.positional().empty()) throw Error("sheet", "expected SCENE... and -o sheet.png");
    ViewOptions view;
    view.width = view.height = 800;
    RenderOptions render;
    apply_render_options(a, view, render);
    view.corner = a.int_or("corner", 0);
    const ViewStrategy strategy = parse_view_strategy(a.get_or("view", "corner2center"));

    std::vector<std::filesystem::path> scenes;
    for (const auto& p : a.positional()) {
        const bool is_collection =
            std::filesystem::is_directory(p) && !std::filesystem::exists(p + "/objects.json");
        if (!is_collection) {
            scenes.emplace_back(p);
            continue;
        }
        for (const auto& e : std::filesystem::directory_iterator(p))
            if (e.is_directory()) scenes.push_back(e.path());
    }
    std::sort(scenes.begin(), scenes.end());
    auto renderer = make_renderer();
    std::vector<Tile> tiles;
    for (const auto& path : scenes) {
        const Scene s = load_scene(path);
        ViewOptions v = view;
        if (!a.get("corner") && strategy != ViewStrategy::BirdsEye)
            v.corner = least_blocked_corner(*renderer, s, strategy, v, render);
        const RenderResult r = renderer->render(s, static_camera(strategy, s.bounds(), v), render);
        tiles.push_back(
            {r.color, s.name,
             std::to_string(s.objects.size()) + " objects, " + std::to_string(s.points.size()) + " points",
             0});
    }
    const ImageRgb sheet = contact_sheet(tiles, a.int_or("columns", 5), a.int_or("tile-width", 360));
    write_png(*out, sheet);
    std::printf("wrote %s (%zu scenes)\n", out->c_str(), tiles.size());
    return 0;
}

} // namespace sg::app
