#include "view_args.h"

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

namespace {
// W or WxH, whole numbers only ("16x16junk" and "1e3" are refused).
void parse_size(const std::string& s, ViewOptions& view) {
    const size_t x = s.find('x');
    const auto side = [&](std::string_view text) {
        return int(check_range(parse_integer(text, "--size"), limits::kImageSide, "--size"));
    };
    view.width = side(std::string_view(s).substr(0, x));
    view.height = x == std::string::npos ? view.width : side(std::string_view(s).substr(x + 1));
}

float option_float(const Args& a, const char* name, float fallback, const NumberRange& range) {
    return float(a.number_in(name, fallback, range));
}
} // namespace

void apply_view_args(const Args& a, ViewOptions& view) {
    if (auto s = a.get("size")) parse_size(*s, view);
    view.fov_y_deg = option_float(a, "fov", view.fov_y_deg, limits::kFov);
    if (const auto placement = a.get("placement")) view.placement = parse_placement(printable(*placement));
    view.back_m = option_float(a, "back", view.back_m, limits::kCameraOffset);
    view.rise_m = option_float(a, "rise", view.rise_m, limits::kCameraOffset);
    view.eye_height_m = option_float(a, "eye-height", view.eye_height_m, limits::kCameraOffset);
    view.corner = int(check_range(int64_t(a.int_or("corner", view.corner)), limits::kCorner, "--corner"));
    limits::check_view_options(view, "--");
}

} // namespace sg::app
