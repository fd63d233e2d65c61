#pragma once
// CPU-side images: RGB8 colour (row 0 = top) and float depth in metres (0 = background).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sg {

struct ImageRgb {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels; // width * height * 3, row-major, top row first
    ImageRgb() = default;
    ImageRgb(int w, int h, uint8_t fill = 255) : width(w), height(h), pixels(size_t(w) * h * 3, fill) {}
    [[nodiscard]] bool empty() const { return pixels.empty(); }
    uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * 3]; }
    [[nodiscard]] const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 3]; }
};

struct DepthImage {
    int width = 0;
    int height = 0;
    std::vector<float> meters; // view depth; 0 where nothing was drawn
    [[nodiscard]] float at(int x, int y) const { return meters[size_t(y) * width + x]; }
};

void write_png(const std::filesystem::path& path, const ImageRgb& image);
std::vector<uint8_t> encode_png(const ImageRgb& image);
std::vector<uint8_t> encode_jpeg(const ImageRgb& image, int quality = 90);
ImageRgb read_png(const std::filesystem::path& path);
ImageRgb decode_image(const std::vector<uint8_t>& bytes); // PNG or JPEG
ImageRgb resize(const ImageRgb& image, int width, int height);
// Depth as a 16-bit-looking greyscale PNG for people: near = dark, far = light, background white.
ImageRgb depth_to_image(const DepthImage& depth);

} // namespace sg
