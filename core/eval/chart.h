#pragma once
// Bar charts as PNG-ready images, drawn with the marker font: one per split table of a run (and one
// per experiment), so a report has its figure without a plotting stack.
#include "image/image.h"

#include <string>
#include <vector>

namespace sg {

struct Bar {
    std::string label;
    double percent = 0.0; // 0..100
    std::string group;    // bars of one group share a colour (e.g. "Acc@0.25"); legend when several
};

ImageRgb bar_chart(const std::string& title, const std::vector<Bar>& bars, int width = 900, int height = 520);

} // namespace sg
