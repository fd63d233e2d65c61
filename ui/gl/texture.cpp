#include "gl/texture.h"

#include "render/gl_table.h"

#include <cstring>

namespace sg::ui {

Texture::~Texture() {
    // Normally released already; at exit without a current context gl() throws and the driver frees the
    // texture with its context.
    try {
        release();
    } catch (const std::exception&) {
    }
}

void Texture::release() {
    if (tex_) gl().DeleteTextures(1, &tex_);
    tex_ = 0;
    clear();
}

void Texture::upload(const ImageRgb& image) {
    if (image.empty()) return clear();
    auto& g = gl();
    if (!tex_) {
        g.GenTextures(1, &tex_);
        g.BindTexture(GL_TEXTURE_2D, tex_);
        const int filter = filter_ == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
        g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    g.BindTexture(GL_TEXTURE_2D, tex_);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 1); // RGB rows are not 4-byte aligned
    if (image.width != width_ || image.height != height_)
        g.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     image.pixels.data());
    else
        g.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGB, GL_UNSIGNED_BYTE,
                        image.pixels.data());
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    width_ = image.width;
    height_ = image.height;
}

ImageRgb read_framebuffer(int width, int height) {
    auto& g = gl();
    std::vector<uint8_t> rows(size_t(width) * height * 3);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    g.ReadBuffer(GL_BACK);
    g.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    ImageRgb out(width, height);
    for (int y = 0; y < height; ++y) // GL's first row is the bottom one
        std::memcpy(out.at(0, y), &rows[size_t(height - 1 - y) * width * 3], size_t(width) * 3);
    return out;
}

} // namespace sg::ui
