#pragma once
// A linked GLSL program built from embedded shader files; compile errors carry the shader's name.
#include "render/gl_table.h"

#include <string>

namespace sg {

class GlProgram {
  public:
    GlProgram() = default;
    GlProgram(const char* vertex_name, const char* fragment_name);
    ~GlProgram();
    GlProgram(GlProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }
    GlProgram& operator=(GlProgram&& other) noexcept;
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    void use() const { gl().UseProgram(id_); }
    [[nodiscard]] GLint uniform(const char* name) const { return gl().GetUniformLocation(id_, name); }

  private:
    GLuint id_ = 0;
};

} // namespace sg
