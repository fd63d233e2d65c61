#include "synth/texture.h"

#include "util/error.h"

#include <stb_image.h>

#include <cmath>

namespace sg::synth {

glm::vec3 Texture::sample(glm::vec2 uv) const {
    const float u = uv.x - std::floor(uv.x);
    const float v = uv.y - std::floor(uv.y);
    const int x = std::min(width - 1, int(u * float(width)));
    const int y = std::min(height - 1, int((1.0f - v) * float(height)));
    const size_t at = (size_t(y) * size_t(width) + size_t(x)) * 3;
    return glm::vec3(rgb[at], rgb[at + 1], rgb[at + 2]) / 255.0f;
}

Texture decode_texture(const std::vector<uint8_t>& bytes, const std::string& name) {
    if (bytes.empty()) throw Error(name, "empty texture file");
    int w = 0, h = 0, channels = 0;
    uint8_t* pixels = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 3);
    if (!pixels) throw Error(name, std::string("cannot decode texture: ") + stbi_failure_reason());
    Texture t;
    t.width = w;
    t.height = h;
    t.rgb.assign(pixels, pixels + size_t(w) * size_t(h) * 3);
    stbi_image_free(pixels);
    if (w <= 0 || h <= 0) throw Error(name, "texture has no pixels");
    // Integer sums keep the mean independent of summation order.
    uint64_t sum[3] = {0, 0, 0};
    for (size_t i = 0; i < t.rgb.size(); i += 3)
        for (int c = 0; c < 3; ++c)
            sum[c] += t.rgb[i + size_t(c)];
    const double n = double(size_t(w) * size_t(h)) * 255.0;
    t.mean = glm::vec3(float(double(sum[0]) / n), float(double(sum[1]) / n), float(double(sum[2]) / n));
    return t;
}

} // namespace sg::synth
