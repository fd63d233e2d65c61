#include "image/image.h"

#include "util/error.h"
#include "util/input_file.h"

#include <stb_image.h>
#include <stb_image_resize.h>
#include <stb_image_write.h>

#include <algorithm>
#include <fstream>
#include <limits>

namespace sg {

namespace {
// The largest image any reader decodes: the largest --size. Larger ones are refused before decoding.
constexpr int64_t kMaxImagePixels = int64_t(8192) * 8192;

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    auto* bytes = static_cast<uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}
} // namespace

// encode_png is in png_encode.cpp.

std::vector<uint8_t> encode_jpeg(const ImageRgb& image, int quality) {
    std::vector<uint8_t> out;
    if (!stbi_write_jpg_to_func(append_bytes, &out, image.width, image.height, 3, image.pixels.data(),
                                quality))
        throw Error("JPEG encoding failed");
    return out;
}

void write_png(const std::filesystem::path& path, const ImageRgb& image) {
    const auto bytes = encode_png(image);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), "cannot open for writing");
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!f) throw Error(path.string(), "write failed");
}

ImageRgb decode_image(const std::vector<uint8_t>& bytes) {
    int w = 0, h = 0, n = 0;
    // The header's size before any pixel: a 1 MB PNG of zeros can claim 20000 x 20000 and inflate to 1 GB.
    if (stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n) &&
        int64_t(w) * int64_t(h) > kMaxImagePixels)
        throw Error("the image is " + std::to_string(w) + " x " + std::to_string(h) +
                    " pixels, over the limit of " + std::to_string(kMaxImagePixels) +
                    " (kMaxImagePixels, 8192 x 8192)");
    uint8_t* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 3);
    if (!data) throw Error(std::string("cannot decode image: ") + stbi_failure_reason());
    ImageRgb img;
    img.width = w;
    img.height = h;
    img.pixels.assign(data, data + size_t(w) * h * 3);
    stbi_image_free(data);
    return img;
}

ImageRgb read_png(const std::filesystem::path& path) {
    require_regular_file(path); // a FIFO would block the open forever
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), "cannot open image");
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    try {
        return decode_image(bytes);
    } catch (const Error& e) {
        throw e.within(path.string());
    }
}

ImageRgb resize(const ImageRgb& image, int width, int height) {
    ImageRgb out(width, height);
    stbir_resize_uint8(image.pixels.data(), image.width, image.height, 0, out.pixels.data(), width, height, 0,
                       3);
    return out;
}

ImageRgb depth_to_image(const DepthImage& depth) {
    float lo = std::numeric_limits<float>::max(), hi = 0.0f;
    for (float d : depth.meters)
        if (d > 0.0f) {
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    ImageRgb img(depth.width, depth.height, 255);
    const float range = hi > lo ? hi - lo : 1.0f;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (d <= 0.0f) continue;
            const auto v = uint8_t(20.0f + 200.0f * (d - lo) / range);
            uint8_t* p = img.at(x, y);
            p[0] = p[1] = p[2] = v;
        }
    return img;
}

} // namespace sg
