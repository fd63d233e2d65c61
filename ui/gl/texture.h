#pragma once
// An RGB image on the GPU for ImGui::Image, uploaded through the project's GL table (never gl* by name).
#include "image/image.h"

#include <imgui.h>

#include <cstdint>

namespace sg::ui {

// Nearest for images shown 1:1 (the 3D view): the same pixels as linear there, and on llvmpipe a
// cheaper sample for each of them. Linear for images shown scaled.
enum class TextureFilter { Linear, Nearest };

class Texture {
  public:
    explicit Texture(TextureFilter filter = TextureFilter::Linear) : filter_(filter) {}
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    void upload(const ImageRgb& image); // reallocates only when the size changes
    [[nodiscard]] ImTextureID id() const {
        return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex_));
    }
    [[nodiscard]] bool empty() const { return tex_ == 0 || width_ == 0; }
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    void clear() { width_ = height_ = 0; }
    void release(); // frees the GL texture now, while the context is current

  private:
    TextureFilter filter_;
    unsigned tex_ = 0;
    int width_ = 0, height_ = 0;
};

// The current GL framebuffer (the window's back buffer) as an image, top row first.
ImageRgb read_framebuffer(int width, int height);

} // namespace sg::ui
