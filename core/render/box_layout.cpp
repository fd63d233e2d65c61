#include "render/box_layout.h"

#include <algorithm>

namespace sg {

namespace {

// A box whose largest side reaches this is room-scale (a counter along a wall, a "floor" box), and one
// whose footprint reaches this is large (a bed, a big table): drawn solid either would fill much of a
// view and hide everything behind it.
constexpr float kRoomScaleSide_m = 2.5f, kLargeFootprint_m2 = 2.0f;
// A box holds another when it holds that one's centre and is at least this many times its volume: a
// chair and the backpack on it, not two overlapping chairs.
constexpr float kHolderVolumeRatio = 2.0f;
// The floor reaches this far beyond the layout, and lies this far below its lowest box (never level with
// a box bottom, whose depth it must not fight).
constexpr float kFloorMargin_m = 0.3f, kFloorDrop_m = 0.01f;
const Rgb8 kFloorColor{236, 234, 228};

} // namespace

std::vector<bool> see_through_boxes(const std::vector<Object>& objects) {
    std::vector<bool> out(objects.size(), false);
    for (size_t i = 0; i < objects.size(); ++i) {
        const Box& b = objects[i].box;
        if (std::max({b.size.x, b.size.y, b.size.z}) >= kRoomScaleSide_m ||
            b.size.x * b.size.y >= kLargeFootprint_m2) {
            out[i] = true;
            continue;
        }
        for (size_t j = 0; j < objects.size() && !out[i]; ++j)
            out[i] = j != i && b.volume() >= kHolderVolumeRatio * objects[j].box.volume() &&
                     b.contains(objects[j].box.center);
    }
    return out;
}

BoxLayout box_layout(const std::vector<Object>& objects, const glm::vec3& eye, bool wireframe) {
    BoxLayout l;
    if (objects.empty()) return l;
    const std::vector<bool> glass = see_through_boxes(objects);
    std::vector<bool> solid(glass.size());
    for (size_t i = 0; i < glass.size(); ++i)
        solid[i] = !glass[i];
    l.solid = box_faces_toward(objects, solid, eye);
    l.glass = box_faces_toward(objects, glass, eye);
    if (wireframe) l.edges = box_edges(objects);

    Box bounds = objects.front().box;
    for (const auto& o : objects)
        bounds = bounds.united(o.box);
    const glm::vec3 lo = bounds.min() - kFloorMargin_m, hi = bounds.max() + kFloorMargin_m;
    const float z = bounds.min().z - kFloorDrop_m;
    if (eye.z > z) {
        const glm::vec3 c[4] = {{lo.x, lo.y, z}, {hi.x, lo.y, z}, {hi.x, hi.y, z}, {lo.x, hi.y, z}};
        for (int k : {0, 1, 2, 0, 2, 3}) {
            l.floor.positions.push_back(c[k]);
            l.floor.colors.push_back(kFloorColor);
        }
    }
    return l;
}

void composite_glass(ImageRgb& color, DepthImage& depth, const ImageRgb& glass_color,
                     const DepthImage& glass_depth) {
    for (size_t i = 0; i < depth.meters.size(); ++i) {
        const float g = glass_depth.meters[i];
        float& d = depth.meters[i];
        if (!glass_tints(g, d)) continue;
        for (size_t k = 3 * i; k < 3 * i + 3; ++k)
            color.pixels[k] = glass_tint(color.pixels[k], glass_color.pixels[k]);
        if (d == 0.0f) d = g;
    }
}

} // namespace sg
