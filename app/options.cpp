#include "options.h"

#include "pipeline/option_limits.h"
#include "scene/io.h"
#include "util/terminal_text.h"

#include <cstdio>

namespace sg::app {

const std::set<std::string> kRenderOptionNames = {"size",           "fov",          "mode",
                                                  "point-px",       "point-radius", "ceiling-cut",
                                                  "no-ceiling-cut", "background",   "no-texture"};
const std::set<std::string> kGroundingOptionNames = {
    "view",          "placement",  "agent",           "no-render",      "no-positions", "layout",
    "no-fam",        "no-pam",     "markers",         "text",           "corner",       "back",
    "rise",          "eye-height", "depth-tolerance", "min-visible-px", "ranked-olt",   "views",
    "no-free-space", "profile",    "release-dir"};
const std::set<std::string> kSnapshotOptionNames = {"reference", "threshold"};
const std::set<std::string> kFlagNames = {"no-ceiling-cut",
                                          "no-texture",
                                          "no-render",
                                          "no-positions",
                                          "layout",
                                          "no-fam",
                                          "no-pam",
                                          "help",
                                          "json",
                                          "no-cache",
                                          "replay",
                                          "ranked-olt",
                                          "no-free-space",
                                          "require-alignment",
                                          "allow-insecure-key"};

const char* kRenderHelp = R"(rendering:
  --size W[xH]          image size (default 1000x1000)
  --fov DEG             vertical field of view (default 90)
  --mode M              auto | points | mesh | boxes (default auto: mesh, else points, else boxes)
  --point-px N          splat diameter in pixels (default 3)
  --point-radius M      splat radius in metres instead (perspective-correct)
  --ceiling-cut M       remove everything above top - M metres (default 0.3; turns the cut on where the
                        profile has none, as the release's)
  --no-ceiling-cut      keep the ceiling
  --background R,G,B    background colour 0-255 (default 255,255,255)
  --no-texture          draw geometry in flat grey (texture ablation)
)";
const char* kGroundingHelp = R"(grounding:
  --agent NAME          offline (default) | vlm
  --view NAME           query (default, Perspective Adaptation) | bev | center2corner | edge2center | corner2center
  --placement P         how the query-aligned camera is placed: framed (default: the paper's pose and
                        its neighbours, scored by how much of the candidates and an anchor a probe render
                        shows) | paper (the paper's pose exactly) | release (the public code's)
  --views N             1 (default), 2 or 4 views of the query, with the same marker ids (framed placement)
  --no-free-space       static strategies keep their eye where the bounding box puts it, even in a wall
  --back M --rise M     paper placement: step back / up from the scene centre (default 1.0 / 1.0)
  --eye-height M        height of the scene centre above the floor (default 1.5)
  --corner K            corner / edge index 0-3 of the static strategies
  --markers S           all (paper, project) | candidates (the release: matched targets and anchors only)
  --text S              all (paper, project, release: every object in the table) | candidates: only the
                        candidates and anchors listed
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

namespace {
float option_float(const Args& a, const char* name, float fallback, const NumberRange& range) {
    return float(a.number_in(name, fallback, range));
}
} // namespace

void apply_render_options(const Args& a, ViewOptions& view, RenderOptions& render) {
    apply_view_args(a, view);
    if (auto mode = a.get("mode")) render.mode = parse_render_mode(*mode);
    render.point_px = option_float(a, "point-px", render.point_px, limits::kPointPx);
    render.point_radius_m = option_float(a, "point-radius", render.point_radius_m, limits::kPointRadius);
    render.ceiling_cut_m = option_float(a, "ceiling-cut", render.ceiling_cut_m, limits::kCeilingCut);
    if (a.get("ceiling-cut"))
        render.ceiling_cut = true; // a depth given turns the cut on (the release has none)
    if (a.flag("no-ceiling-cut")) render.ceiling_cut = false;
    if (a.flag("no-texture")) render.texture = false;
    if (auto bg = a.get("background")) {
        const glm::vec3 c = parse_vec3(*bg, "background");
        for (int i = 0; i < 3; ++i)
            check_range(c[i], {0, 255, "(a colour channel)"}, "--background");
        render.background = Rgb8(c);
    }
    limits::check_render_options(render, "--");
}

GroundingOptions grounding_options(const Args& a, const ProfileChoice* profile) {
    GroundingOptions o;
    // The profile first, then every option given on top of it.
    const ProfileChoice choice = profile ? *profile : profile_from_args(a);
    apply_profile(*choice.profile, choice.release, o);
    apply_render_options(a, o.view_options, o.render_options);
    o.view = parse_view_strategy(a.get_or("view", "query"));
    o.views = a.int_or("views", o.views);
    if (o.views != 1 && o.views != 2 && o.views != 4)
        throw Error("--views", "expected 1, 2 or 4, got " + std::to_string(o.views));
    if (a.flag("no-free-space")) o.free_space = false;
    if (a.flag("no-render")) o.render = false;
    if (a.flag("no-positions")) o.positions_in_text = false;
    if (a.flag("layout")) o.layout = true;
    if (a.flag("no-texture")) o.texture = false;
    if (a.flag("no-fam")) o.fam = false;
    if (a.flag("no-pam")) o.pam = false;
    auto scope = [&](const char* name, Scope fallback) {
        const auto given = a.get(name);
        if (!given) return fallback;
        if (*given == "all") return Scope::All;
        if (*given == "candidates") return Scope::CandidatesAndAnchors;
        throw Error(std::string("--") + name, "expected all or candidates, got '" + printable(*given) + "'");
    };
    o.markers = scope("markers", o.markers);
    o.text = scope("text", o.text);
    o.depth_tolerance_m = option_float(a, "depth-tolerance", o.depth_tolerance_m, limits::kDepthTolerance);
    o.min_visible_pixels = a.int_or("min-visible-px", o.min_visible_pixels);
    limits::check_grounding_options(o, "--"); // the defaults too, and the fields set above
    return o;
}

int snapshot_check(const Args& a, const ImageRgb& image, const std::filesystem::path& output) {
    const auto ref = a.get("reference");
    if (!ref) return 0;
    SnapshotMetric m;
    m.threshold = a.number_in("threshold", m.threshold, {0, 1, "(a share of pixels)"});
    const auto dir = output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
    const SnapshotResult r = check_snapshot(image, *ref, dir, m);
    std::printf("snapshot: %s\n", r.message.c_str());
    return r.status == SnapshotStatus::Mismatch ? 1 : 0;
}

} // namespace sg::app
