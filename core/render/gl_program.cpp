#include "render/gl_program.h"

#include "render/embedded_shaders.h"
#include "util/error.h"

#include <vector>

namespace sg {

namespace {
GLuint compile(GLenum type, const char* name) {
    auto& g = gl();
    const char* source = embedded_shader(name);
    GLuint s = g.CreateShader(type);
    g.ShaderSource(s, 1, &source, nullptr);
    g.CompileShader(s);
    GLint ok = 0;
    g.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::vector<char> log(4096);
        g.GetShaderInfoLog(s, GLsizei(log.size()), nullptr, log.data());
        g.DeleteShader(s);
        throw Error(std::string("shaders/") + name, std::string("compile error: ") + log.data());
    }
    return s;
}
} // namespace

GlProgram::GlProgram(const char* vertex_name, const char* fragment_name) {
    auto& g = gl();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_name);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_name);
    id_ = g.CreateProgram();
    g.AttachShader(id_, vs);
    g.AttachShader(id_, fs);
    g.LinkProgram(id_);
    g.DeleteShader(vs);
    g.DeleteShader(fs);
    GLint ok = 0;
    g.GetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::vector<char> log(4096);
        g.GetProgramInfoLog(id_, GLsizei(log.size()), nullptr, log.data());
        throw Error(std::string(vertex_name) + " + " + fragment_name,
                    std::string("link error: ") + log.data());
    }
}

GlProgram::~GlProgram() {
    if (id_) gl().DeleteProgram(id_);
}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
    std::swap(id_, other.id_);
    return *this;
}

} // namespace sg
