#pragma once
// Numbered markers of the visual prompt: placed at the centre of each object's visible part, nudged
// so that no two overlap, drawn with a real font so they stay readable at 1000 x 1000.
#include "prompt/visibility.h"
#include "image/image.h"

#include <vector>

namespace sg {

struct Marker {
    int id = -1;
    float x = 0.0f, y = 0.0f;               // marker centre in pixels, after nudging
    float anchor_x = 0.0f, anchor_y = 0.0f; // centre of the visible part, before nudging
    int width = 0, height = 0;              // marker box in pixels
    int visible_pixels = 0;
    int projected_pixels = 0;
    bool is_candidate = false;
    bool is_anchor = false;

    [[nodiscard]] bool overlaps(const Marker& o, int margin = 2) const;
};

struct MarkerStyle {
    float font_px = 0.0f; // 0: 26 px at a 1000 px tall image, scaled with the height
};

// One marker per object with at least min_visible_pixels visible pixels.
std::vector<Marker> place_markers(const std::vector<ObjectVisibility>& visibility, int image_width,
                                  int image_height, int min_visible_pixels, const MarkerStyle& style = {});
void draw_markers(ImageRgb& image, const std::vector<Marker>& markers, const MarkerStyle& style = {});

// Which markers a reader can use: inside the image and not covered by a marker drawn after it
// (draw_markers paints in order). A crowded placement keeps a marker on its object even when it overlaps.
std::vector<bool> legible_markers(const std::vector<Marker>& markers, int image_width, int image_height);
// Markers that touch another marker's box, drawn before or after.
int overlapping_markers(const std::vector<Marker>& markers);

} // namespace sg
