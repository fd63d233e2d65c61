#include "options.h"

#include "scene/io.h"

#include <cstdio>
#include <sstream>

namespace sg::app {

const std::set<std::string> kRenderOptionNames = {"size",           "fov",          "mode",
                                                  "point-px",       "point-radius", "ceiling-cut",
                                                  "no-ceiling-cut", "background",   "no-texture"};
const std::set<std::string> kGroundingOptionNames = {
    "view",   "placement",  "agent",           "no-render",      "no-positions", "layout",
    "no-fam", "no-pam",     "markers",         "text",           "corner",       "back",
    "rise",   "eye-height", "depth-tolerance", "min-visible-px", "ranked-olt"};
const std::set<std::string> kSnapshotOptionNames = {"reference", "threshold"};
const std::set<std::string> kFlagNames = {
    "no-ceiling-cut", "no-texture", "no-render", "no-positions", "layout",     "no-fam",           "no-pam",
    "help",           "json",       "no-cache",  "replay",       "ranked-olt", "require-alignment"};

const char* kRenderHelp = R"(rendering:
  --size W[xH]          image size (default 1000x1000)
  --fov DEG             vertical field of view (default 90)
  --mode M              auto | points | mesh | boxes (default auto: mesh, else points, else boxes)
  --point-px N          splat diameter in pixels (default 3)
  --point-radius M      splat radius in metres instead (perspective-correct)
  --ceiling-cut M       remove everything above top - M metres (default 0.3)
  --no-ceiling-cut      keep the ceiling
  --background R,G,B    background colour 0-255 (default 255,255,255)
  --no-texture          draw geometry in flat grey (texture ablation)
)";
const char* kGroundingHelp = R"(grounding:
  --agent NAME          offline (default) | vlm
  --view NAME           query (default, Perspective Adaptation) | bev | center2corner | edge2center | corner2center
  --placement P         paper (default) | release: how the query-aligned camera is placed
  --back M --rise M     paper placement: step back / up from the scene centre (default 1.0 / 1.0)
  --eye-height M        height of the scene centre above the floor (default 1.5)
  --corner K            corner / edge index 0-3 of the static strategies
  --markers S           all (paper) | candidates (release: candidates and anchors only)
  --text S              all (paper) | candidates: objects listed in the spatial text
  --no-render           skip rendering and markers (offline agent only)
  ablations (paper, Table 3): --no-positions --layout --no-texture --no-fam --no-pam
  --depth-tolerance M   visibility depth test tolerance (default 0.1)
  --min-visible-px N    fewer visible pixels means no marker (default 8)
  --ranked-olt          the OLT lists a detector's boxes best first (SeeGround's Mask3D tables do): boxes
                        without a "score" field are scored by that order, and the offline agent trusts
                        the early ones more
)";
const char* kSnapshotHelp = R"(snapshot checks (for your CI):
  --reference PNG       compare the image with PNG: exit 1 on mismatch and write <name>.diff.png beside the
                        output; a missing reference is written and reported
  --threshold T         share of pixels allowed to differ by more than 8 levels (default 0.002)
)";

Scene load_scene_for(const Args& args, const std::filesystem::path& path) {
    Scene scene = load_scene(path, LoadOptions{args.flag("require-alignment")});
    if (args.flag("ranked-olt")) score_by_listing_order(scene.objects);
    return scene;
}

std::set<std::string> names(std::initializer_list<std::set<std::string>> groups,
                            std::initializer_list<std::string> extra) {
    std::set<std::string> out(extra);
    for (const auto& g : groups)
        out.insert(g.begin(), g.end());
    out.insert("help");
    return out;
}

glm::vec3 parse_vec3(const std::string& text, const std::string& option) {
    glm::vec3 v;
    char c1 = 0, c2 = 0;
    std::istringstream in(text);
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !in.eof())
        throw Error("--" + option, "expected x,y,z, got '" + text + "'");
    return v;
}

void apply_render_options(const Args& a, ViewOptions& view, RenderOptions& render) {
    if (auto s = a.get("size")) {
        int w = 0, h = 0;
        char x = 0;
        std::istringstream in(*s);
        in >> w;
        if (in >> x)
            in >> h;
        else
            h = w;
        if (w < 16 || h < 16 || w > 8192 || h > 8192 || (x && x != 'x'))
            throw Error("--size", "expected W or WxH between 16 and 8192, got '" + *s + "'");
        view.width = w;
        view.height = h;
    }
    view.fov_y_deg = float(a.number_or("fov", view.fov_y_deg));
    if (view.fov_y_deg <= 1.0f || view.fov_y_deg >= 179.0f)
        throw Error("--fov", "must be between 1 and 179 degrees");
    render.mode = parse_render_mode(a.get_or("mode", "auto"));
    render.point_px = float(a.number_or("point-px", render.point_px));
    render.point_radius_m = float(a.number_or("point-radius", render.point_radius_m));
    render.ceiling_cut_m = float(a.number_or("ceiling-cut", render.ceiling_cut_m));
    render.ceiling_cut = !a.flag("no-ceiling-cut");
    render.texture = !a.flag("no-texture");
    if (auto bg = a.get("background")) {
        const glm::vec3 c = parse_vec3(*bg, "background");
        render.background = Rgb8(glm::clamp(c, glm::vec3(0.0f), glm::vec3(255.0f)));
    }
}

GroundingOptions grounding_options(const Args& a) {
    GroundingOptions o;
    apply_render_options(a, o.view_options, o.render_options);
    o.view = parse_view_strategy(a.get_or("view", "query"));
    const std::string placement = a.get_or("placement", "paper");
    if (placement != "paper" && placement != "release")
        throw Error("--placement", "expected paper or release, got '" + placement + "'");
    o.view_options.placement = placement == "paper" ? Placement::Paper : Placement::Release;
    o.view_options.back_m = float(a.number_or("back", o.view_options.back_m));
    o.view_options.rise_m = float(a.number_or("rise", o.view_options.rise_m));
    o.view_options.eye_height_m = float(a.number_or("eye-height", o.view_options.eye_height_m));
    o.view_options.corner = a.int_or("corner", 0);
    o.render = !a.flag("no-render");
    o.positions_in_text = !a.flag("no-positions");
    o.layout = a.flag("layout");
    o.texture = !a.flag("no-texture");
    o.fam = !a.flag("no-fam");
    o.pam = !a.flag("no-pam");
    auto scope = [&](const char* name) {
        const std::string s = a.get_or(name, "all");
        if (s == "all") return Scope::All;
        if (s == "candidates") return Scope::CandidatesAndAnchors;
        throw Error(std::string("--") + name, "expected all or candidates, got '" + s + "'");
    };
    o.markers = scope("markers");
    o.text = scope("text");
    o.depth_tolerance_m = float(a.number_or("depth-tolerance", o.depth_tolerance_m));
    o.min_visible_pixels = a.int_or("min-visible-px", o.min_visible_pixels);
    return o;
}

int snapshot_check(const Args& a, const ImageRgb& image, const std::filesystem::path& output) {
    const auto ref = a.get("reference");
    if (!ref) return 0;
    SnapshotMetric m;
    m.threshold = a.number_or("threshold", m.threshold);
    const auto dir = output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
    const SnapshotResult r = check_snapshot(image, *ref, dir, m);
    std::printf("snapshot: %s\n", r.message.c_str());
    return r.status == SnapshotStatus::Mismatch ? 1 : 0;
}

} // namespace sg::app
