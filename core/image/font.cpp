#include "image/font.h"

#include "util/error.h"

#include <stb_truetype.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace sg {

struct Font::Info {
    stbtt_fontinfo info;
};

const Font& Font::default_font() {
    static const Font font([] {
        const char* env = std::getenv("SG_FONT");
        return std::string(env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf");
    }());
    return font;
}

Font::Font(const std::string& path) : info_(std::make_unique<Info>()) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path, "font not found (install fonts-dejavu-core or set SG_FONT to a .ttf file)");
    ttf_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    if (!stbtt_InitFont(&info_->info, ttf_.data(), stbtt_GetFontOffsetForIndex(ttf_.data(), 0)))
        throw Error(path, "not a TrueType font");
}

Font::~Font() = default;

std::pair<int, int> Font::measure(const std::string& text, float px) const {
    const float scale = stbtt_ScaleForPixelHeight(&info_->info, px);
    float width = 0.0f;
    for (size_t i = 0; i < text.size(); ++i) {
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&info_->info, (unsigned char)text[i], &advance, &lsb);
        width += float(advance) * scale;
        if (i + 1 < text.size())
            width += scale * float(stbtt_GetCodepointKernAdvance(&info_->info, (unsigned char)text[i],
                                                                 (unsigned char)text[i + 1]));
    }
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info_->info, &ascent, &descent, &gap);
    return {int(std::ceil(width)), int(std::ceil(float(ascent - descent) * scale))};
}

void Font::draw(ImageRgb& image, int x, int y, const std::string& text, float px,
                const unsigned char color[3]) const {
    const float scale = stbtt_ScaleForPixelHeight(&info_->info, px);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info_->info, &ascent, &descent, &gap);
    const int baseline = y + int(std::round(float(ascent) * scale));
    float pen = float(x);
    for (size_t i = 0; i < text.size(); ++i) {
        const int cp = (unsigned char)text[i];
        int w = 0, h = 0, xoff = 0, yoff = 0;
        unsigned char* bitmap =
            stbtt_GetCodepointBitmap(&info_->info, scale, scale, cp, &w, &h, &xoff, &yoff);
        for (int by = 0; by < h; ++by)
            for (int bx = 0; bx < w; ++bx) {
                const int ix = int(pen) + xoff + bx, iy = baseline + yoff + by;
                if (ix < 0 || iy < 0 || ix >= image.width || iy >= image.height) continue;
                const float a = bitmap[by * w + bx] / 255.0f;
                uint8_t* p = image.at(ix, iy);
                for (int c = 0; c < 3; ++c)
                    p[c] = uint8_t(std::lround(p[c] * (1.0f - a) + color[c] * a));
            }
        stbtt_FreeBitmap(bitmap, nullptr);
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(&info_->info, cp, &advance, &lsb);
        pen += float(advance) * scale;
        if (i + 1 < text.size())
            pen += scale * float(stbtt_GetCodepointKernAdvance(&info_->info, cp, (unsigned char)text[i + 1]));
    }
}

} // namespace sg
