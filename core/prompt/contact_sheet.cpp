#include "prompt/contact_sheet.h"

#include "image/font.h"
#include "util/terminal_text.h"

#include <algorithm>

namespace sg {

namespace {
// A caption cut to fit its tile with "..." (at a UTF-8 character boundary): a long label drew on into the
// neighbouring tile's caption. Control characters are shown escaped, like on the terminal.
std::string clipped_caption(const Font& font, const std::string& caption, float px, int width) {
    std::string text = printable(caption);
    if (font.measure(text, px).first <= width) return text;
    while (!text.empty()) {
        while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80)
            text.pop_back(); // continuation bytes, then the character's first byte
        if (!text.empty()) text.pop_back();
        if (font.measure(text + "...", px).first <= width) return text + "...";
    }
    return text;
}
} // namespace

ImageRgb contact_sheet(const std::vector<Tile>& tiles, int columns, int tile_width) {
    if (tiles.empty()) return {};
    columns = std::max(1, std::min(columns, int(tiles.size())));
    const int rows = (int(tiles.size()) + columns - 1) / columns;
    const int pad = 12, caption_h = 52;
    int tile_h = 0;
    for (const auto& t : tiles)
        tile_h = std::max(tile_h, t.image.empty() ? 0 : tile_width * t.image.height / t.image.width);
    ImageRgb sheet(pad + columns * (tile_width + pad), pad + rows * (tile_h + caption_h + pad), 245);
    const Font& font = Font::default_font();
    const uint8_t dark[3] = {30, 30, 30}, grey[3] = {90, 90, 90};
    const uint8_t green[3] = {20, 150, 40}, red[3] = {200, 30, 30};
    for (size_t i = 0; i < tiles.size(); ++i) {
        const int x0 = pad + int(i % columns) * (tile_width + pad);
        const int y0 = pad + int(i / columns) * (tile_h + caption_h + pad);
        const Tile& t = tiles[i];
        if (!t.image.empty()) {
            const int h = tile_width * t.image.height / t.image.width;
            const ImageRgb scaled = resize(t.image, tile_width, h);
            if (t.frame) {
                const uint8_t* c = t.frame == 1 ? green : red;
                for (int y = -4; y < h + 4; ++y)
                    for (int x = -4; x < tile_width + 4; ++x)
                        if (x0 + x >= 0 && y0 + y >= 0 && x0 + x < sheet.width && y0 + y < sheet.height)
                            std::copy(c, c + 3, sheet.at(x0 + x, y0 + y));
            }
            for (int y = 0; y < h; ++y)
                std::copy(scaled.at(0, y), scaled.at(0, y) + 3 * tile_width, sheet.at(x0, y0 + y));
        }
        font.draw(sheet, x0, y0 + tile_h + 6, clipped_caption(font, t.caption, 20.0f, tile_width), 20.0f,
                  dark);
        font.draw(sheet, x0, y0 + tile_h + 29, clipped_caption(font, t.subcaption, 16.0f, tile_width), 16.0f,
                  grey);
    }
    return sheet;
}

} // namespace sg
