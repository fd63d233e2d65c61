#pragma once
// Decoded RGB textures (PNG/JPEG via stb_image) and their sampling with repeat wrapping.
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sg::synth {

struct Texture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb; // row 0 = top of the image
    glm::vec3 mean{0.0f};     // linear 0..1 average, for tinting and colour names

    // OBJ convention: v = 0 is the bottom row; coordinates outside [0,1) repeat.
    [[nodiscard]] glm::vec3 sample(glm::vec2 uv) const;
};

// Throws sg::Error naming the texture when the bytes are not a decodable image.
Texture decode_texture(const std::vector<uint8_t>& bytes, const std::string& name);

} // namespace sg::synth
