// encode_png writes its own PNG (zlib, slices deflated in parallel): the pixels must come back
// exactly, for one slice and for several, odd sizes included.
#include "render/image.h"

#include <catch2/catch.hpp>

namespace {
sg::ImageRgb pattern(int w, int h) {
    sg::ImageRgb img(w, h, 0);
    uint32_t s = 12345;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        // Flat runs (like a render's background) mixed with noise (like splats).
        s = s * 1664525u + 1013904223u;
        img.pixels[i] = (i / 3000) % 2 ? uint8_t(s >> 24) : uint8_t(i / 3000);
    }
    return img;
}
} // namespace

TEST_CASE("encode_png: pixels round-trip exactly, one slice or several, odd sizes", "[image]") {
    for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {333, 517}, {1000, 1000}, {200001, 2}, {1, 3000}}) {
        INFO(w << "x" << h);
        const sg::ImageRgb img = pattern(w, h);
        const std::vector<uint8_t> png = sg::encode_png(img);
        REQUIRE(png.size() > 8);
        CHECK(png[1] == 'P');
        const sg::ImageRgb back = sg::decode_image(png);
        CHECK(back.width == w);
        CHECK(back.height == h);
        CHECK((back.pixels == img.pixels)); // no expansion of a million values
    }
}

TEST_CASE("encode_png refuses an empty image", "[image]") {
    CHECK_THROWS(sg::encode_png(sg::ImageRgb{}));
}
