#include "pipeline/option_limits.h"

namespace sg::limits {

void check_view_options(const ViewOptions& v, const std::string& p) {
    check_range(int64_t(v.width), kImageSide, p + "size");
    check_range(int64_t(v.height), kImageSide, p + "size");
    check_range(v.fov_y_deg, kFov, p + "fov");
    check_range(v.back_m, kCameraOffset, p + "back");
    check_range(v.rise_m, kCameraOffset, p + "rise");
    check_range(v.eye_height_m, kCameraOffset, p + "eye-height");
    check_range(int64_t(v.corner), kCorner, p + "corner");
}

void check_render_options(const RenderOptions& r, const std::string& p) {
    check_range(r.point_px, kPointPx, p + "point-px");
    check_range(r.point_radius_m, kPointRadius, p + "point-radius");
    check_range(r.ceiling_cut_m, kCeilingCut, p + "ceiling-cut");
}

void check_grounding_options(const GroundingOptions& o, const std::string& p) {
    check_view_options(o.view_options, p);
    check_render_options(o.render_options, p);
    check_range(o.depth_tolerance_m, kDepthTolerance, p + "depth-tolerance");
    check_range(int64_t(o.min_visible_pixels), kMinVisiblePixels, p + "min-visible-px");
}

} // namespace sg::limits
