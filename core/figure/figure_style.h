#pragma once
// The look of a figure, declared once: print colours, sizes in pixels from points, and what a case's
// outcome is (right, wrong, or unknown when no truth is given).
#include "figure/figure.h"
#include "figure/figure_canvas.h"

#include <optional>

namespace sg::figure {

// Print colours: darker than the inspector's, which are made for a dark screen.
namespace ink {
inline constexpr Rgb8 text{25, 25, 25}, muted{100, 100, 100}, correct{20, 150, 60}, wrong{215, 35, 35},
    truth{150, 50, 230}, candidate{240, 140, 10}, anchor{30, 110, 230}, camera{110, 110, 110};
}

struct Metrics {
    int margin = 0, gap = 0, inner_gap = 0;
    TextStyle caption, caption_italic, title;
    double line_h = 0, title_line_h = 0, outline = 0, thin = 0;
};

// For a figure `width` pixels wide at options.dpi.
Metrics metrics(const FigureOptions& options, int width);
std::optional<bool> correctness(const FigureCase& c);
Rgb8 answer_ink(const FigureCase& c); // the answer's outline and caption

} // namespace sg::figure
