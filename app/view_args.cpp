#include "view_args.h"

#include "pipeline/grounding_settings.h"
#include "pipeline/option_limits.h"
#include "util/terminal_text.h"

namespace sg::app {

glm::vec3 parse_vec3(const std::string& text, const std::string& option) {
    const std::string field = "--" + option;
    glm::vec3 v;
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const size_t comma = i < 2 ? text.find(',', start) : text.size();
        if (comma == std::string::npos) throw Error(field, "expected x,y,z, got '" + printable(text) + "'");
        v[i] = float(check_range(parse_number(std::string_view(text).substr(start, comma - start), field),
                                 {-3e38, 3e38}, field)); // in float range; each option narrows it further
        start = comma + 1;
    }
    return v;
}

void apply_settings(const Args& a, GroundingOptions& o) {
    for (const Setting& s : grounding_settings()) {
        const std::string where = "--" + s.option;
        if (s.is_switch()) {
            if (a.flag(s.option)) s.set(o, s.switch_value, where);
        } else if (const auto text = a.get(s.option)) {
            s.set(o, s.parse(*text, where), where);
        }
    }
    // A depth given turns the cut on, where a profile (the release's) has none.
    if (a.get("ceiling-cut") && !a.flag("no-ceiling-cut")) o.render_options.ceiling_cut = true;
    limits::check_grounding_options(o, "--"); // the defaults too
}

void apply_view_args(const Args& a, ViewOptions& view) {
    GroundingOptions o;
    o.view_options = view;
    apply_settings(a, o);
    view = o.view_options;
}

} // namespace sg::app
