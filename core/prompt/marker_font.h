#pragma once
// The size of a marker's number, for those that draw markers again at another image size (figures).
#include "prompt/markers.h"

namespace sg {

// The number's height in pixels that `style` gives an image `image_height` pixels tall.
float marker_font_px(const MarkerStyle& style, int image_height);

} // namespace sg
