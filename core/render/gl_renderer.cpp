// The GL renderer: points, meshes and layout boxes into an offscreen framebuffer with a colour and a
// float view-depth attachment, read back to the CPU. Same code on an OSMesa or a GLFW context.
#include "render/box_layout.h"
#include "render/gl_backend.h"
#include "render/gl_program.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "util/error.h"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <limits>

namespace sg {

namespace {

// One vertex stream (positions + normalised colours) on the GPU.
struct GpuStream {
    GLuint vao = 0, vbo_pos = 0, vbo_col = 0, ebo = 0;
    GLsizei count = 0; // vertices, or indices when ebo != 0

    void upload(const glm::vec3* pos, const Rgb8* col, size_t n, const glm::uvec3* faces = nullptr,
                size_t n_faces = 0) {
        auto& g = gl();
        if (!vao) {
            g.GenVertexArrays(1, &vao);
            g.GenBuffers(1, &vbo_pos);
            g.GenBuffers(1, &vbo_col);
        }
        g.BindVertexArray(vao);
        g.BindBuffer(GL_ARRAY_BUFFER, vbo_pos);
        g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * sizeof(glm::vec3)), pos, GL_STATIC_DRAW);
        g.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        g.EnableVertexAttribArray(0);
        g.BindBuffer(GL_ARRAY_BUFFER, vbo_col);
        g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * sizeof(Rgb8)), col, GL_STATIC_DRAW);
        g.VertexAttribPointer(1, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
        g.EnableVertexAttribArray(1);
        count = GLsizei(n);
        if (faces) {
            if (!ebo) g.GenBuffers(1, &ebo);
            g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
            g.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(n_faces * sizeof(glm::uvec3)), faces,
                         GL_STATIC_DRAW);
            count = GLsizei(n_faces * 3);
        }
        g.BindVertexArray(0);
    }
    void release() {
        if (!vao) return;
        auto& g = gl();
        g.DeleteVertexArrays(1, &vao);
        GLuint bufs[] = {vbo_pos, vbo_col, ebo};
        g.DeleteBuffers(ebo ? 3 : 2, bufs);
        *this = {};
    }
};

// Identifies the scene whose geometry is on the GPU, so a run over many queries uploads it once.
struct SceneKey {
    const void* points = nullptr;
    size_t n_points = 0;
    const void* mesh = nullptr;
    size_t n_faces = 0;
    const void* objects = nullptr;
    size_t n_objects = 0;
    bool operator==(const SceneKey&) const = default;
};

SceneKey key_of(const Scene& s) {
    return {s.points.positions.data(),         s.points.size(),  s.mesh ? s.mesh->positions.data() : nullptr,
            s.mesh ? s.mesh->faces.size() : 0, s.objects.data(), s.objects.size()};
}

class GlRenderer final : public Renderer {
  public:
    GlRenderer(std::unique_ptr<OsmesaContext> owned, GlTable table)
        : owned_(std::move(owned)), table_(table) {
        activate();
        points_ = GlProgram("points.vert.glsl", "points.frag.glsl");
        mesh_ = GlProgram("mesh.vert.glsl", "mesh.frag.glsl");
    }
    ~GlRenderer() override {
        activate();
        for (auto* s : {&points_gpu_, &mesh_gpu_, &floor_gpu_, &solid_gpu_, &glass_gpu_, &edges_gpu_})
            s->release();
        release_framebuffer();
    }

    [[nodiscard]] std::string backend() const override { return owned_ ? "osmesa" : "gl"; }

    RenderResult render(const Scene& scene, const Camera& camera, const RenderOptions& options) override {
        activate();
        auto& g = gl();
        RenderResult result;
        result.camera = camera;
        result.mode = resolve_render_mode(scene, options.mode);
        const Box bounds = scene.bounds();
        const bool cut = options.ceiling_cut && result.mode != RenderMode::Boxes;
        result.clip_z = cut ? bounds.max().z - options.ceiling_cut_m : std::numeric_limits<float>::infinity();

        upload_if_needed(scene);
        ensure_framebuffer(camera.width, camera.height);
        g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        g.Viewport(0, 0, camera.width, camera.height);
        clear(options.background);
        g.Enable(GL_DEPTH_TEST);
        g.DepthFunc(GL_LESS);

        const glm::mat4 view = camera.view(), proj = camera.projection();
        const float clip = cut ? result.clip_z : 1e30f;
        switch (result.mode) {
        case RenderMode::Points:
            draw_points(view, proj, camera, options, clip);
            break;
        case RenderMode::Mesh:
            draw_triangles(mesh_gpu_, view, proj, options, clip, true);
            break;
        default:
            draw_boxes(scene, camera, view, proj, options);
            break;
        }
        read_back(camera.width, camera.height, result);
        if (result.mode == RenderMode::Boxes && glass_gpu_.count > 0)
            composite_glass(result.color, result.depth, glass_.color, glass_.depth);
        g.BindFramebuffer(GL_FRAMEBUFFER, 0);
        return result;
    }

  private:
    void activate() {
        if (owned_) owned_->make_current();
        set_current_gl(owned_ ? &owned_->table() : &table_);
    }

    void upload_if_needed(const Scene& s) {
        const SceneKey k = key_of(s);
        if (k == key_ && uploaded_) return;
        points_gpu_.upload(s.points.positions.data(), s.points.colors.data(), s.points.size());
        if (s.mesh && !s.mesh->empty())
            mesh_gpu_.upload(s.mesh->positions.data(), s.mesh->colors.data(), s.mesh->positions.size(),
                             s.mesh->faces.data(), s.mesh->faces.size());
        key_ = k;
        uploaded_ = true;
    }

    void set_common(const GlProgram& p, const glm::mat4& view, const glm::mat4& proj, const RenderOptions& o,
                    float clip) {
        auto& g = gl();
        p.use();
        g.UniformMatrix4fv(p.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
        g.UniformMatrix4fv(p.uniform("u_proj"), 1, GL_FALSE, glm::value_ptr(proj));
        g.Uniform1f(p.uniform("u_clip_z"), clip);
        g.Uniform1i(p.uniform("u_texture"), o.texture ? 1 : 0);
    }

    void draw_points(const glm::mat4& view, const glm::mat4& proj, const Camera& cam, const RenderOptions& o,
                     float clip) {
        auto& g = gl();
        set_common(points_, view, proj, o, clip);
        g.Uniform1f(points_.uniform("u_point_px"), o.point_px);
        g.Uniform1f(points_.uniform("u_world_radius"), o.point_radius_m);
        g.Uniform1f(points_.uniform("u_focal_px"), cam.focal_px());
        g.Enable(GL_PROGRAM_POINT_SIZE);
        g.BindVertexArray(points_gpu_.vao);
        g.DrawArrays(GL_POINTS, 0, points_gpu_.count);
    }

    void draw_triangles(const GpuStream& s, const glm::mat4& view, const glm::mat4& proj,
                        const RenderOptions& o, float clip, bool indexed) {
        auto& g = gl();
        set_common(mesh_, view, proj, o, clip);
        g.Uniform1i(mesh_.uniform("u_shade"), 1);
        g.BindVertexArray(s.vao);
        if (indexed)
            g.DrawElements(GL_TRIANGLES, s.count, GL_UNSIGNED_INT, nullptr);
        else
            g.DrawArrays(GL_TRIANGLES, 0, s.count);
    }

    // Colour to the background, view depth to 0, depth buffer cleared.
    void clear(Rgb8 background) {
        auto& g = gl();
        const float bg[4] = {background.x / 255.0f, background.y / 255.0f, background.z / 255.0f, 1.0f};
        const float zero[4] = {0, 0, 0, 0};
        g.ClearBufferfv(GL_COLOR, 0, bg);
        g.ClearBufferfv(GL_COLOR, 1, zero);
        g.Clear(GL_DEPTH_BUFFER_BIT);
    }

    // The passes of render/box_layout.h; the glass is drawn alone first and read back for the composite.
    void draw_boxes(const Scene& s, const Camera& cam, const glm::mat4& view, const glm::mat4& proj,
                    const RenderOptions& o) {
        auto& g = gl();
        const BoxLayout l = box_layout(s.objects, cam.eye, o.box_wireframe);
        for (auto [stream, v] : {std::pair{&floor_gpu_, &l.floor}, std::pair{&solid_gpu_, &l.solid},
                                 std::pair{&glass_gpu_, &l.glass}, std::pair{&edges_gpu_, &l.edges}})
            stream->upload(v->positions.data(), v->colors.data(), v->positions.size());
        if (glass_gpu_.count > 0) {
            draw_triangles(glass_gpu_, view, proj, o, 1e30f, false);
            read_back(cam.width, cam.height, glass_);
            clear(o.background);
        }
        if (floor_gpu_.count > 0) {
            RenderOptions floor_options = o; // the floor keeps its colour in the texture ablation
            floor_options.texture = true;
            draw_triangles(floor_gpu_, view, proj, floor_options, 1e30f, false);
            // Out of the depth image and the depth buffer: painted first, it hides nothing.
            const float zero[4] = {0, 0, 0, 0};
            g.ClearBufferfv(GL_COLOR, 1, zero);
            g.Clear(GL_DEPTH_BUFFER_BIT);
        }
        // Faces pushed back a little so their own edges win the depth test.
        g.Enable(GL_POLYGON_OFFSET_FILL);
        g.PolygonOffset(1.0f, 1.0f);
        draw_triangles(solid_gpu_, view, proj, o, 1e30f, false);
        g.Disable(GL_POLYGON_OFFSET_FILL);
        if (edges_gpu_.count == 0) return;
        g.Uniform1i(mesh_.uniform("u_shade"), 0);
        g.BindVertexArray(edges_gpu_.vao);
        g.DrawArrays(GL_LINES, 0, edges_gpu_.count);
    }

    void ensure_framebuffer(int w, int h) {
        if (fbo_ && w == fb_w_ && h == fb_h_) return;
        release_framebuffer();
        auto& g = gl();
        g.GenFramebuffers(1, &fbo_);
        g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        g.GenRenderbuffers(3, rbo_);
        const GLenum formats[3] = {GL_RGBA8, GL_R32F, GL_DEPTH_COMPONENT24};
        const GLenum attach[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
        for (int i = 0; i < 3; ++i) {
            g.BindRenderbuffer(GL_RENDERBUFFER, rbo_[i]);
            g.RenderbufferStorage(GL_RENDERBUFFER, formats[i], w, h);
            g.FramebufferRenderbuffer(GL_FRAMEBUFFER, attach[i], GL_RENDERBUFFER, rbo_[i]);
        }
        const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        g.DrawBuffers(2, bufs);
        if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error("OpenGL", "offscreen framebuffer " + std::to_string(w) + "x" + std::to_string(h) +
                                      " is incomplete");
        fb_w_ = w;
        fb_h_ = h;
    }

    void release_framebuffer() {
        if (!fbo_) return;
        auto& g = gl();
        g.DeleteRenderbuffers(3, rbo_);
        g.DeleteFramebuffers(1, &fbo_);
        fbo_ = 0;
    }

    struct Frame {
        ImageRgb color;
        DepthImage depth;
    };

    template <class Target> void read_back(int w, int h, Target& r) {
        auto& g = gl();
        rgba_.resize(size_t(w) * h * 4);
        depth_.resize(size_t(w) * h);
        g.PixelStorei(GL_PACK_ALIGNMENT, 1);
        g.ReadBuffer(GL_COLOR_ATTACHMENT0);
        g.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
        g.ReadBuffer(GL_COLOR_ATTACHMENT1);
        g.ReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, depth_.data());
        r.color = ImageRgb(w, h);
        r.depth.width = w;
        r.depth.height = h;
        r.depth.meters.resize(size_t(w) * h);
        // GL rows start at the bottom; images start at the top.
        for (int y = 0; y < h; ++y) {
            const size_t src = size_t(h - 1 - y) * w;
            uint8_t* dst = r.color.at(0, y);
            for (int x = 0; x < w; ++x) {
                std::memcpy(dst + 3 * x, &rgba_[(src + x) * 4], 3);
            }
            std::memcpy(&r.depth.meters[size_t(y) * w], &depth_[src], size_t(w) * sizeof(float));
        }
    }

    std::unique_ptr<OsmesaContext> owned_;
    GlTable table_;
    GlProgram points_, mesh_;
    GpuStream points_gpu_, mesh_gpu_;
    GpuStream floor_gpu_, solid_gpu_, glass_gpu_, edges_gpu_; // layout boxes, per frame (they face the eye)
    Frame glass_;                                             // the see-through faces alone
    SceneKey key_;
    bool uploaded_ = false;
    GLuint fbo_ = 0, rbo_[3] = {0, 0, 0};
    int fb_w_ = 0, fb_h_ = 0;
    std::vector<uint8_t> rgba_;
    std::vector<float> depth_;
};

} // namespace

std::unique_ptr<Renderer> make_osmesa_renderer() {
    auto ctx = std::make_unique<OsmesaContext>();
    GlTable t = ctx->table();
    return std::make_unique<GlRenderer>(std::move(ctx), t);
}

std::unique_ptr<Renderer> make_renderer_on_current_context(const GetProcAddress& get_proc) {
    return std::make_unique<GlRenderer>(nullptr, load_gl_table(get_proc));
}

} // namespace sg
