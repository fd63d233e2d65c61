#pragma once
// A case's views drawn into the figure: the agent's view with the answer's and the truth's outlines
// under its numbers, and the 3D overview with every outline the inspector's 3D view shows.
#include "figure/figure_style.h"
#include "figure/figure_views.h"

namespace sg::figure {

void draw_prompted(Canvas& canvas, const FigureCase& c, const RenderedView& v, int x, int y,
                   const Metrics& m);
void draw_overview(Canvas& canvas, const FigureCase& c, const RenderedView& v, int x, int y,
                   const Metrics& m);

} // namespace sg::figure
