#include "eval/chart.h"

#include "image/font.h"

#include <algorithm>
#include <cstdio>

namespace sg {

namespace {
void fill_rect(ImageRgb& img, int x0, int y0, int x1, int y1, const unsigned char c[3]) {
    x0 = std::clamp(x0, 0, img.width), x1 = std::clamp(x1, 0, img.width);
    y0 = std::clamp(y0, 0, img.height), y1 = std::clamp(y1, 0, img.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            std::copy(c, c + 3, img.at(x, y));
}

// Colour-blind-safe palette (Okabe-Ito), one colour per group.
const unsigned char kPalette[][3] = {
    {0, 114, 178}, {230, 159, 0}, {0, 158, 115}, {204, 121, 167}, {86, 180, 233}};
} // namespace

ImageRgb bar_chart(const std::string& title, const std::vector<Bar>& bars, int width, int height) {
    ImageRgb img(width, height, 255);
    const Font& font = Font::default_font();
    const unsigned char ink[3] = {30, 30, 30}, grid[3] = {225, 225, 225};
    font.draw(img, 20, 14, title, 26.0f, ink);

    std::vector<std::string> groups;
    for (const auto& b : bars)
        if (std::find(groups.begin(), groups.end(), b.group) == groups.end()) groups.push_back(b.group);
    const int left = 70, right = width - 20, top = 70, bottom = height - 70;
    for (int pct = 0; pct <= 100; pct += 20) {
        const int y = bottom - (bottom - top) * pct / 100;
        fill_rect(img, left, y, right, y + 1, grid);
        const std::string tick = std::to_string(pct) + "%";
        font.draw(img, left - 10 - font.measure(tick, 16.0f).first, y - 9, tick, 16.0f, ink);
    }
    if (groups.size() > 1) {
        int x = right;
        for (size_t g = groups.size(); g-- > 0;) {
            x -= font.measure(groups[g], 16.0f).first + 34;
            fill_rect(img, x, 22, x + 18, 40, kPalette[g % 5]);
            font.draw(img, x + 24, 22, groups[g], 16.0f, ink);
        }
    }
    if (bars.empty()) return img;
    const double slot = double(right - left) / double(bars.size());
    const int bar_w = std::max(4, int(slot * 0.7));
    for (size_t i = 0; i < bars.size(); ++i) {
        const auto& b = bars[i];
        const size_t g = size_t(std::find(groups.begin(), groups.end(), b.group) - groups.begin());
        const int cx = left + int(slot * (double(i) + 0.5));
        const int h = int((bottom - top) * std::clamp(b.percent, 0.0, 100.0) / 100.0);
        fill_rect(img, cx - bar_w / 2, bottom - h, cx + bar_w / 2, bottom, kPalette[g % 5]);
        char value[16];
        std::snprintf(value, sizeof value, "%.1f", b.percent);
        const int vw = font.measure(value, 16.0f).first;
        font.draw(img, cx - vw / 2, bottom - h - 22, value, 16.0f, ink);
        float px = 17.0f;
        while (px > 10.0f && font.measure(b.label, px).first > int(slot) - 4)
            px -= 1.0f;
        font.draw(img, cx - font.measure(b.label, px).first / 2, bottom + 10, b.label, px, ink);
    }
    fill_rect(img, left, bottom, right, bottom + 2, ink);
    return img;
}

} // namespace sg
