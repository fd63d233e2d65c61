#pragma once
// The project's own GL function table. libOSMesa and libGL export the same gl* symbols, so nothing
// in the project calls gl* by name: every call goes through this table, filled from the context's
// get-proc-address. That is what lets a GLFW window and an OSMesa context live in one binary.
#include <GL/glcorearb.h>

#include <functional>

namespace sg {

#define SG_GL_FUNCTIONS(X)                                                                                   \
    X(ActiveTexture, PFNGLACTIVETEXTUREPROC)                                                                 \
    X(AttachShader, PFNGLATTACHSHADERPROC)                                                                   \
    X(BindAttribLocation, PFNGLBINDATTRIBLOCATIONPROC)                                                       \
    X(BindBuffer, PFNGLBINDBUFFERPROC)                                                                       \
    X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                                                             \
    X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                                                           \
    X(BindSampler, PFNGLBINDSAMPLERPROC)                                                                     \
    X(BindTexture, PFNGLBINDTEXTUREPROC)                                                                     \
    X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                                                             \
    X(BlendEquation, PFNGLBLENDEQUATIONPROC)                                                                 \
    X(BlendEquationSeparate, PFNGLBLENDEQUATIONSEPARATEPROC)                                                 \
    X(BlendFunc, PFNGLBLENDFUNCPROC)                                                                         \
    X(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)                                                         \
    X(BufferData, PFNGLBUFFERDATAPROC)                                                                       \
    X(BufferSubData, PFNGLBUFFERSUBDATAPROC)                                                                 \
    X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                                               \
    X(Clear, PFNGLCLEARPROC)                                                                                 \
    X(ClearBufferfv, PFNGLCLEARBUFFERFVPROC)                                                                 \
    X(ClearColor, PFNGLCLEARCOLORPROC)                                                                       \
    X(CompileShader, PFNGLCOMPILESHADERPROC)                                                                 \
    X(CreateProgram, PFNGLCREATEPROGRAMPROC)                                                                 \
    X(CreateShader, PFNGLCREATESHADERPROC)                                                                   \
    X(DeleteBuffers, PFNGLDELETEBUFFERSPROC)                                                                 \
    X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                                                       \
    X(DeleteProgram, PFNGLDELETEPROGRAMPROC)                                                                 \
    X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                                                     \
    X(DeleteShader, PFNGLDELETESHADERPROC)                                                                   \
    X(DeleteTextures, PFNGLDELETETEXTURESPROC)                                                               \
    X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                                                       \
    X(DepthFunc, PFNGLDEPTHFUNCPROC)                                                                         \
    X(DepthMask, PFNGLDEPTHMASKPROC)                                                                         \
    X(DetachShader, PFNGLDETACHSHADERPROC)                                                                   \
    X(Disable, PFNGLDISABLEPROC)                                                                             \
    X(DrawArrays, PFNGLDRAWARRAYSPROC)                                                                       \
    X(DrawBuffers, PFNGLDRAWBUFFERSPROC)                                                                     \
    X(DrawElements, PFNGLDRAWELEMENTSPROC)                                                                   \
    X(DrawElementsBaseVertex, PFNGLDRAWELEMENTSBASEVERTEXPROC)                                               \
    X(Enable, PFNGLENABLEPROC)                                                                               \
    X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)                                             \
    X(Finish, PFNGLFINISHPROC)                                                                               \
    X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                                             \
    X(FramebufferTexture2D, PFNGLFRAMEBUFFERTEXTURE2DPROC)                                                   \
    X(GenBuffers, PFNGLGENBUFFERSPROC)                                                                       \
    X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                                                             \
    X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                                                           \
    X(GenTextures, PFNGLGENTEXTURESPROC)                                                                     \
    X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                                                             \
    X(GetAttribLocation, PFNGLGETATTRIBLOCATIONPROC)                                                         \
    X(GetError, PFNGLGETERRORPROC)                                                                           \
    X(GetIntegerv, PFNGLGETINTEGERVPROC)                                                                     \
    X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                                                         \
    X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                                                                   \
    X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                                                           \
    X(GetShaderiv, PFNGLGETSHADERIVPROC)                                                                     \
    X(GetString, PFNGLGETSTRINGPROC)                                                                         \
    X(GetStringi, PFNGLGETSTRINGIPROC)                                                                       \
    X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                                                       \
    X(IsEnabled, PFNGLISENABLEDPROC)                                                                         \
    X(IsProgram, PFNGLISPROGRAMPROC)                                                                         \
    X(LineWidth, PFNGLLINEWIDTHPROC)                                                                         \
    X(LinkProgram, PFNGLLINKPROGRAMPROC)                                                                     \
    X(PixelStorei, PFNGLPIXELSTOREIPROC)                                                                     \
    X(PolygonMode, PFNGLPOLYGONMODEPROC)                                                                     \
    X(PolygonOffset, PFNGLPOLYGONOFFSETPROC)                                                                 \
    X(ReadBuffer, PFNGLREADBUFFERPROC)                                                                       \
    X(ReadPixels, PFNGLREADPIXELSPROC)                                                                       \
    X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)                                                     \
    X(Scissor, PFNGLSCISSORPROC)                                                                             \
    X(ShaderSource, PFNGLSHADERSOURCEPROC)                                                                   \
    X(TexImage2D, PFNGLTEXIMAGE2DPROC)                                                                       \
    X(TexParameteri, PFNGLTEXPARAMETERIPROC)                                                                 \
    X(TexSubImage2D, PFNGLTEXSUBIMAGE2DPROC)                                                                 \
    X(Uniform1f, PFNGLUNIFORM1FPROC)                                                                         \
    X(Uniform1i, PFNGLUNIFORM1IPROC)                                                                         \
    X(Uniform3f, PFNGLUNIFORM3FPROC)                                                                         \
    X(Uniform4f, PFNGLUNIFORM4FPROC)                                                                         \
    X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                                                           \
    X(UseProgram, PFNGLUSEPROGRAMPROC)                                                                       \
    X(VertexAttribIPointer, PFNGLVERTEXATTRIBIPOINTERPROC)                                                   \
    X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                                                     \
    X(Viewport, PFNGLVIEWPORTPROC)

struct GlTable {
#define SG_GL_MEMBER(name, type) type name = nullptr;
    SG_GL_FUNCTIONS(SG_GL_MEMBER)
#undef SG_GL_MEMBER
};

// Fills the table; throws sg::Error naming the first function the context does not provide.
GlTable load_gl_table(const std::function<void*(const char*)>& get_proc);

// The table of the context current on this thread (set by whoever made the context current).
GlTable& gl();
void set_current_gl(const GlTable* table);

} // namespace sg
