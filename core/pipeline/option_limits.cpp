#include "pipeline/option_limits.h"

#include "pipeline/grounding_settings.h"

namespace sg::limits {

// Each setting's own check, run on the value it holds: the ranges stay where the settings are declared.
void check_grounding_options(const GroundingOptions& o, const std::string& p) {
    for (const Setting& s : grounding_settings()) {
        GroundingOptions scratch = o;
        s.set(scratch, s.get(o), p + s.option);
    }
}

void check_view_options(const ViewOptions& v, const std::string& p) {
    GroundingOptions o;
    o.view_options = v;
    check_grounding_options(o, p);
}

void check_render_options(const RenderOptions& r, const std::string& p) {
    GroundingOptions o;
    o.render_options = r;
    check_grounding_options(o, p);
}

} // namespace sg::limits
