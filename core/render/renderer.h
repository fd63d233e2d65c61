#pragma once
// The renderer interface: one scene + one camera -> colour and depth. Backends are chosen by name:
//   "cpu"    the CPU rasteriser (render/cpu_renderer.h): every core, no GL, no context;
//   "osmesa" GL on an offscreen OSMesa context owned by the renderer (Mesa's llvmpipe, no X server);
//   "gl"     GL on a context the caller made current (the GUI's window): make_renderer_on_current_context;
//   "auto"   $SG_RENDER_BACKEND when set, else "cpu". The chain was chosen by measurement: on the 2-core
//            reference machine cpu beats osmesa for points at every size, meshes and boxes
//            (bench/RESULTS.md), and its images agree with GL's within the snapshot tolerance
//            (tests/test_cpu_renderer.cpp). cpu needs nothing at run time, so nothing follows it.
#include "image/image.h"
#include "scene/scene.h"
#include "util/enum_table.h"
#include "view/camera.h"

#include <functional>
#include <memory>
#include <span>
#include <string>

namespace sg {

#define SG_RENDER_MODES(X) X(Auto) X(Points) X(Mesh) X(Boxes)
enum class RenderMode { SG_RENDER_MODES(SG_ENUM_ENUMERATOR) };
inline constexpr size_t kRenderModeCount = 0 SG_RENDER_MODES(SG_ENUM_PLUS_ONE);
// The modes' words, in enum order (render_options.cpp): parse, print, --help and Python's RenderMode.
std::span<const EnumNames<RenderMode>> render_mode_rows();
RenderMode parse_render_mode(const std::string& name); // a row's name or alias; throws naming --mode
std::string to_string(RenderMode mode);
// What a backend draws for `mode` (Auto: mesh if present, else points, else boxes); throws sg::Error when
// the scene lacks the geometry asked for.
RenderMode resolve_render_mode(const Scene& scene, RenderMode mode);

struct RenderOptions {
    RenderMode mode = RenderMode::Auto; // Auto: mesh if present, else points, else boxes
    float point_px = 3.0f;              // splat diameter in pixels...
    float point_radius_m = 0.0f;        // ...or a world radius when > 0
    bool ceiling_cut = true;            // remove everything above top - ceiling_cut_m (closed-room look)
    float ceiling_cut_m = 0.3f;
    Rgb8 background{255, 255, 255};
    bool texture = true;       // false: draw geometry in one flat grey (the "texture" ablation)
    bool box_wireframe = true; // edges drawn over solid boxes
    bool operator==(const RenderOptions&) const = default;
};

struct RenderResult {
    ImageRgb color;
    DepthImage depth;
    Camera camera;
    RenderMode mode = RenderMode::Points; // what was actually drawn
    float clip_z = 0.0f;                  // height above which geometry was removed (inf when none)
};

class Renderer {
  public:
    virtual ~Renderer() = default;
    [[nodiscard]] virtual std::string backend() const = 0;
    virtual RenderResult render(const Scene& scene, const Camera& camera, const RenderOptions& options) = 0;
};

using GetProcAddress = std::function<void*(const char*)>;

// "auto" | "cpu" | "osmesa" (see the top of this file); throws sg::Error for any other name.
std::unique_ptr<Renderer> make_renderer(const std::string& backend = "auto");
// A renderer on the caller's current GL context (the GUI's GLFW window).
std::unique_ptr<Renderer> make_renderer_on_current_context(const GetProcAddress& get_proc);

// Colour used for an object label in box renders and highlights: stable per label.
Rgb8 label_color(const std::string& label);

} // namespace sg
