// encode_png writes its own PNG (zlib, slices deflated in parallel): the pixels must come back
// exactly, for one slice and for several, odd sizes included.
#include "image/image.h"

#include <catch2/catch.hpp>

#include <thread>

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

TEST_CASE("encode_png gives the same bytes whether it runs alone or beside other encodes", "[image]") {
    // The response cache keys on the image's hash: an encode that found the shared pool busy (and ran
    // its slices itself) must not write different bytes.
    const sg::ImageRgb img = pattern(1000, 1000);
    const std::vector<uint8_t> alone = sg::encode_png(img);
    std::vector<std::vector<uint8_t>> out(6);
    std::vector<std::thread> threads;
    for (auto& o : out)
        threads.emplace_back([&] {
            for (int i = 0; i < 3; ++i)
                o = sg::encode_png(img);
        });
    for (auto& t : threads)
        t.join();
    for (const auto& o : out)
        CHECK((o == alone));
}
