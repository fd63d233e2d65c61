// Marker placement in crowded views: the cell grid that keeps 10,000 markers fast (bench/bench_markers.cpp
// times it) must place every marker exactly where checking it against every placed marker does, and
// legible_markers / overlapping_markers must count what the all-pairs checks count.
#include "image/font.h"
#include "prompt/markers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

using namespace sg;

namespace {
// The placement as it was first written: every candidate position against every placed marker.
std::vector<Marker> place_all_pairs(const std::vector<ObjectVisibility>& visibility, int w, int h) {
    const Font& font = Font::default_font();
    const float px = std::max(11.0f, 26.0f * float(h) / 1000.0f);
    std::vector<Marker> wanted;
    for (const auto& v : visibility) {
        if (v.visible_pixels < 1) continue;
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
                if (fits(x, y)) m.x = x, m.y = y, done = true;
            }
        }
        if (!done) {
            m.x = std::clamp(m.anchor_x, float(m.width) / 2, float(w) - float(m.width) / 2);
            m.y = std::clamp(m.anchor_y, float(m.height) / 2, float(h) - float(m.height) / 2);
        }
        placed.push_back(m);
    }
    return placed;
}

std::vector<ObjectVisibility> scattered(size_t n, int w, int h, unsigned seed, int first_id) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> x(0.0f, float(w)), y(0.0f, float(h));
    std::uniform_int_distribution<int> pixels(1, 3000);
    std::vector<ObjectVisibility> out(n);
    for (size_t i = 0; i < n; ++i) {
        out[i].id = first_id + int(i);
        out[i].centre = {x(rng), y(rng)};
        out[i].visible_pixels = out[i].projected_pixels = pixels(rng);
    }
    return out;
}
} // namespace

TEST_CASE("crowded markers: the grid places each marker where the all-pairs search does",
          "[prompt][markers]") {
    // Sparse, crowded and hopelessly crowded views; ids of one to five digits, so widths differ.
    for (const auto& [n, w, h, first_id] :
         {std::tuple{30, 1000, 1000, 1}, std::tuple{300, 640, 480, 7}, std::tuple{900, 400, 400, 95},
          std::tuple{600, 1000, 700, 99990}}) {
        INFO(n << " objects on " << w << " x " << h);
        const auto objects = scattered(size_t(n), w, h, unsigned(n + w), first_id);
        const auto got = place_markers(objects, w, h, 1);
        const auto want = place_all_pairs(objects, w, h);
        REQUIRE(got.size() == want.size());
        for (size_t i = 0; i < got.size(); ++i) {
            INFO("marker " << i << ", id " << want[i].id);
            CHECK(got[i].id == want[i].id);
            CHECK(got[i].x == want[i].x);
            CHECK(got[i].y == want[i].y);
        }
        // The ceiling's counts, against the all-pairs definitions.
        int overlapping = 0;
        std::vector<bool> legible(got.size(), true);
        for (size_t i = 0; i < got.size(); ++i) {
            bool any = false;
            for (size_t j = 0; j < got.size(); ++j)
                if (i != j && got[i].overlaps(got[j], 0)) {
                    any = true;
                    if (j > i) legible[i] = false;
                }
            overlapping += any;
            const Marker& m = got[i];
            if (m.x - float(m.width) / 2 < 0 || m.y - float(m.height) / 2 < 0 ||
                m.x + float(m.width) / 2 > float(w) || m.y + float(m.height) / 2 > float(h))
                legible[i] = false;
        }
        CHECK(overlapping_markers(got) == overlapping);
        CHECK(legible_markers(got, w, h) == legible);
    }
}
