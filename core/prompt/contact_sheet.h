#pragma once
// A grid of captioned images (strategy comparisons, the shipped-scene overview).
#include "image/image.h"

#include <string>
#include <vector>

namespace sg {

struct Tile {
    ImageRgb image;
    std::string caption;           // first line, bold
    std::string subcaption;        // second line
    int frame = 0;                 // 0 none, 1 green (correct), 2 red (wrong)
};

// Tiles are scaled to tile_width keeping their aspect ratio, `columns` per row.
ImageRgb contact_sheet(const std::vector<Tile>& tiles, int columns, int tile_width);

} // namespace sg
