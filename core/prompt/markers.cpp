#include "prompt/markers.h"

#include "image/font.h"
#include "prompt/marker_font.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace sg {

namespace {
void fill_rect(ImageRgb& img, int x0, int y0, int x1, int y1, const uint8_t c[3]) {
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x)
            std::copy(c, c + 3, img.at(x, y));
}

void draw_line(ImageRgb& img, glm::vec2 a, glm::vec2 b, const uint8_t c[3]) {
    const int n = int(std::ceil(glm::length(b - a))) + 1;
    for (int i = 0; i <= n; ++i) {
        const glm::vec2 p = a + (b - a) * (float(i) / float(n));
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                const int x = int(p.x) + dx, y = int(p.y) + dy;
                if (x >= 0 && y >= 0 && x < img.width && y < img.height) std::copy(c, c + 3, img.at(x, y));
            }
    }
}
} // namespace

float marker_font_px(const MarkerStyle& s, int image_height) {
    return s.font_px > 0.0f ? s.font_px : std::max(11.0f, 26.0f * float(image_height) / 1000.0f);
}

bool Marker::overlaps(const Marker& o, int margin) const {
    return std::fabs(x - o.x) * 2.0f < float(width + o.width + 2 * margin) &&
           std::fabs(y - o.y) * 2.0f < float(height + o.height + 2 * margin);
}

std::vector<Marker> place_markers(const std::vector<ObjectVisibility>& visibility, int w, int h,
                                  int min_visible_pixels, const MarkerStyle& style) {
    const Font& font = Font::default_font();
    const float px = marker_font_px(style, h);
    std::vector<Marker> wanted;
    for (const auto& v : visibility) {
        if (v.visible_pixels < std::max(1, min_visible_pixels)) continue;
        Marker m;
        m.id = v.id;
        m.anchor_x = m.x = v.centre.x;
        m.anchor_y = m.y = v.centre.y;
        const auto [tw, th] = font.measure(std::to_string(v.id), px);
        m.width = tw + int(px * 0.5f);
        m.height = th + int(px * 0.15f);
        m.visible_pixels = v.visible_pixels;
        m.projected_pixels = v.projected_pixels;
        wanted.push_back(m);
    }
    // Small objects first: their marker must stay close, a large object's can move within it.
    std::stable_sort(wanted.begin(), wanted.end(),
                     [](const Marker& a, const Marker& b) { return a.visible_pixels < b.visible_pixels; });
    std::vector<Marker> placed;
    const float step = px * 0.3f, max_radius = px * 8.0f;
    for (Marker m : wanted) {
        auto fits = [&](float x, float y) {
            Marker t = m;
            t.x = x;
            t.y = y;
            if (x - float(t.width) / 2 < 0 || y - float(t.height) / 2 < 0 ||
                x + float(t.width) / 2 > float(w) || y + float(t.height) / 2 > float(h))
                return false;
            return std::none_of(placed.begin(), placed.end(), [&](const Marker& p) { return t.overlaps(p); });
        };
        bool done = false;
        for (float r = 0.0f; r <= max_radius && !done; r += step) {
            const int n = r == 0.0f ? 1 : std::max(8, int(2.0f * std::numbers::pi_v<float> * r / step));
            for (int i = 0; i < n && !done; ++i) {
                const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(n);
                const float x = std::clamp(m.anchor_x + r * std::cos(a), float(m.width) / 2,
                                           float(w) - float(m.width) / 2);
                const float y = std::clamp(m.anchor_y - r * std::sin(a), float(m.height) / 2,
                                           float(h) - float(m.height) / 2);
                if (fits(x, y)) {
                    m.x = x;
                    m.y = y;
                    done = true;
                }
            }
        }
        if (!done) { // crowded: keep it on its object rather than drop it
            m.x = std::clamp(m.anchor_x, float(m.width) / 2, float(w) - float(m.width) / 2);
            m.y = std::clamp(m.anchor_y, float(m.height) / 2, float(h) - float(m.height) / 2);
        }
        placed.push_back(m);
    }
    return placed;
}

void draw_markers(ImageRgb& image, const std::vector<Marker>& markers, const MarkerStyle& style) {
    const Font& font = Font::default_font();
    const float px = marker_font_px(style, image.height);
    const uint8_t white[3] = {255, 255, 255}, red[3] = {200, 0, 0}, blue[3] = {20, 60, 200},
                  dark[3] = {40, 40, 40};
    for (const auto& m : markers) {
        const uint8_t* border = m.is_anchor ? blue : m.is_candidate ? red : dark;
        if (glm::length(glm::vec2(m.x - m.anchor_x, m.y - m.anchor_y)) > px * 0.6f) {
            draw_line(image, {m.anchor_x, m.anchor_y}, {m.x, m.y}, border);
            fill_rect(image, int(m.anchor_x) - 2, int(m.anchor_y) - 2, int(m.anchor_x) + 3,
                      int(m.anchor_y) + 3, border);
        }
        const int x0 = int(std::lround(m.x - float(m.width) / 2)),
                  y0 = int(std::lround(m.y - float(m.height) / 2));
        const int b = std::max(1, int(px / 12.0f));
        fill_rect(image, x0 - b, y0 - b, x0 + m.width + b, y0 + m.height + b, border);
        fill_rect(image, x0, y0, x0 + m.width, y0 + m.height, white);
        const std::string text = std::to_string(m.id);
        const auto [tw, th] = font.measure(text, px);
        font.draw(image, x0 + (m.width - tw) / 2, y0 + (m.height - th) / 2, text, px, red);
    }
}

std::vector<bool> legible_markers(const std::vector<Marker>& markers, int w, int h) {
    std::vector<bool> legible(markers.size(), true);
    for (size_t i = 0; i < markers.size(); ++i) {
        const Marker& m = markers[i];
        if (m.x - float(m.width) / 2 < 0 || m.y - float(m.height) / 2 < 0 ||
            m.x + float(m.width) / 2 > float(w) || m.y + float(m.height) / 2 > float(h))
            legible[i] = false;
        for (size_t j = i + 1; j < markers.size() && legible[i]; ++j)
            if (m.overlaps(markers[j], 0)) legible[i] = false;
    }
    return legible;
}

int overlapping_markers(const std::vector<Marker>& markers) {
    int n = 0;
    for (size_t i = 0; i < markers.size(); ++i)
        for (size_t j = 0; j < markers.size(); ++j)
            if (i != j && markers[i].overlaps(markers[j], 0)) {
                ++n;
                break;
            }
    return n;
}

} // namespace sg
