#include "options.h"

#include "convert.h"
#include "util/error.h"

#include <functional>
#include <vector>

namespace sg::py_bind {

namespace {
struct OptionSpec {
    const char* name;
    OptionGroup group;
    const char* doc;
    std::function<void(GroundingOptions&, py::handle)> apply;
};

float number(py::handle v, const char* name, float lo, float hi) {
    const float f = v.cast<float>();
    if (!(f >= lo && f <= hi))
        throw py::value_error(std::string(name) + ": expected a number in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "], got " + std::string(py::repr(v)));
    return f;
}

Scope scope(py::handle v, const char* name) {
    const auto s = v.cast<std::string>();
    if (s == "all") return Scope::All;
    if (s == "candidates") return Scope::CandidatesAndAnchors;
    throw py::value_error(std::string(name) + ": expected 'all' or 'candidates', got '" + s + "'");
}

const std::vector<OptionSpec>& specs() {
    using G = GroundingOptions;
    using R = OptionGroup;
    static const std::vector<OptionSpec> all = {
        {"size", R::Render, "image size: N or (width, height), 16..8192 (1000)",
         [](G& o, py::handle v) {
             int w = 0, h = 0;
             if (py::isinstance<py::int_>(v)) {
                 w = h = v.cast<int>();
             } else {
                 const auto wh = v.cast<std::pair<int, int>>();
                 w = wh.first, h = wh.second;
             }
             if (w < 16 || h < 16 || w > 8192 || h > 8192)
                 throw py::value_error("size: expected 16..8192 pixels, got " + std::string(py::repr(v)));
             o.view_options.width = w, o.view_options.height = h;
         }},
        {"fov_y_deg", R::Render, "vertical field of view in degrees (90)",
         [](G& o, py::handle v) { o.view_options.fov_y_deg = number(v, "fov_y_deg", 1.001f, 178.999f); }},
        {"mode", R::Render, "'auto' (mesh, else points, else boxes) | 'points' | 'mesh' | 'boxes' ('auto')",
         [](G& o, py::handle v) { o.render_options.mode = parse_render_mode(v.cast<std::string>()); }},
        {"point_px", R::Render, "splat diameter in pixels (3)",
         [](G& o, py::handle v) { o.render_options.point_px = number(v, "point_px", 0.1f, 256.0f); }},
        {"point_radius_m", R::Render, "splat radius in metres instead, when > 0 (0)",
         [](G& o, py::handle v) {
             o.render_options.point_radius_m = number(v, "point_radius_m", 0.0f, 10.0f);
         }},
        {"ceiling_cut", R::Render, "remove everything above top - ceiling_cut_m (True)",
         [](G& o, py::handle v) { o.render_options.ceiling_cut = v.cast<bool>(); }},
        {"ceiling_cut_m", R::Render, "how much of the top is removed, metres (0.3)",
         [](G& o, py::handle v) {
             o.render_options.ceiling_cut_m = number(v, "ceiling_cut_m", 0.0f, 100.0f);
         }},
        {"background", R::Render, "background colour (r, g, b), 0..255 ((255, 255, 255))",
         [](G& o, py::handle v) {
             const glm::vec3 c = v.cast<glm::vec3>();
             o.render_options.background = Rgb8(glm::clamp(c, glm::vec3(0.0f), glm::vec3(255.0f)));
         }},
        {"texture", R::Render, "False: geometry in flat grey (the paper's texture ablation) (True)",
         [](G& o, py::handle v) { o.texture = o.render_options.texture = v.cast<bool>(); }},
        {"corner", R::Render, "which corner / edge the static view strategies use, 0..3 (0)",
         [](G& o, py::handle v) { o.view_options.corner = int(number(v, "corner", 0, 3)); }},
        {"view", R::Grounding,
         "'query' (Perspective Adaptation) | 'bev' | 'center2corner' | 'edge2center' | 'corner2center' "
         "('query')",
         [](G& o, py::handle v) { o.view = parse_view_strategy(v.cast<std::string>()); }},
        {"placement", R::Grounding,
         "query-aligned camera: 'framed' (the paper's pose and its neighbours, scored by a probe render) | "
         "'paper' | 'release' ('framed')",
         [](G& o, py::handle v) { o.view_options.placement = parse_placement(v.cast<std::string>()); }},
        {"views", R::Grounding, "1, 2 or 4 views of the query with the same marker ids (1)",
         [](G& o, py::handle v) {
             o.views = v.cast<int>();
             if (o.views != 1 && o.views != 2 && o.views != 4)
                 throw py::value_error("views: expected 1, 2 or 4, got " + std::to_string(o.views));
         }},
        {"free_space", R::Grounding, "static strategies move an eye that sits in a wall into the room (True)",
         [](G& o, py::handle v) { o.free_space = v.cast<bool>(); }},
        {"render", R::Grounding,
         "False: no image and no markers (offline agent only); evaluate(): default False for 'offline', "
         "True for the other agents (True)",
         [](G& o, py::handle v) { o.render = v.cast<bool>(); }},
        {"positions_in_text", R::Grounding, "3D positions in the spatial text (ablation) (True)",
         [](G& o, py::handle v) { o.positions_in_text = v.cast<bool>(); }},
        {"layout", R::Grounding, "render the object boxes instead of the geometry (ablation) (False)",
         [](G& o, py::handle v) { o.layout = v.cast<bool>(); }},
        {"fam", R::Grounding, "Fusion Alignment: depth-tested markers; False: box centres (True)",
         [](G& o, py::handle v) { o.fam = v.cast<bool>(); }},
        {"pam", R::Grounding, "Perspective Adaptation; False: bird's-eye view (True)",
         [](G& o, py::handle v) { o.pam = v.cast<bool>(); }},
        {"markers", R::Grounding, "'all' (paper) | 'candidates' (candidates and anchors only) ('all')",
         [](G& o, py::handle v) { o.markers = scope(v, "markers"); }},
        {"text", R::Grounding, "objects in the spatial text: 'all' | 'candidates' ('all')",
         [](G& o, py::handle v) { o.text = scope(v, "text"); }},
        {"back_m", R::Grounding, "paper placement: step back from the scene centre, metres (1.0)",
         [](G& o, py::handle v) { o.view_options.back_m = number(v, "back_m", -100.0f, 100.0f); }},
        {"rise_m", R::Grounding, "paper placement: step up, metres (1.0)",
         [](G& o, py::handle v) { o.view_options.rise_m = number(v, "rise_m", -100.0f, 100.0f); }},
        {"eye_height_m", R::Grounding, "height of the scene centre above the floor, metres (1.5)",
         [](G& o, py::handle v) {
             o.view_options.eye_height_m = number(v, "eye_height_m", -100.0f, 100.0f);
         }},
        {"depth_tolerance_m", R::Grounding, "visibility depth-test tolerance, metres (0.1)",
         [](G& o, py::handle v) { o.depth_tolerance_m = number(v, "depth_tolerance_m", 0.0f, 100.0f); }},
        {"min_visible_pixels", R::Grounding, "fewer visible pixels: no marker (8)",
         [](G& o, py::handle v) { o.min_visible_pixels = int(number(v, "min_visible_pixels", 0, 1e9f)); }},
    };
    return all;
}
} // namespace

void apply_options(const py::kwargs& kwargs, OptionGroup allowed, GroundingOptions& options) {
    for (const auto& [key, value] : kwargs) {
        const std::string name = key.cast<std::string>();
        const OptionSpec* spec = nullptr;
        for (const auto& s : specs())
            if (name == s.name && (allowed == OptionGroup::Grounding || s.group == OptionGroup::Render))
                spec = &s;
        if (!spec) throw py::type_error("unexpected keyword argument '" + name + "' (see help())");
        try {
            spec->apply(options, value);
        } catch (const py::cast_error&) {
            throw py::type_error(name + ": " + std::string(py::repr(value)) + " has the wrong type");
        } catch (const Error& e) {
            throw py::value_error(name + ": " + e.what());
        }
    }
}

std::string options_doc(OptionGroup group) {
    std::string out;
    for (const auto& s : specs())
        if (group == OptionGroup::Grounding || s.group == OptionGroup::Render)
            out += std::string("    ") + s.name + ": " + s.doc + "\n";
    return out;
}

} // namespace sg::py_bind
