// Backend selection by name (the chain "auto" follows is documented in render/renderer.h).
#include "render/cpu_renderer.h"
#include "render/gl_backend.h"
#include "util/error.h"

#include <cstdlib>

namespace sg {

std::unique_ptr<Renderer> make_renderer(const std::string& backend) {
    std::string name = backend, origin = "--backend";
    if (name == "auto")
        if (const char* env = std::getenv("SG_RENDER_BACKEND"); env && *env) {
            name = env;
            origin = "SG_RENDER_BACKEND";
        }
    if (name == "auto" || name == "cpu") return make_cpu_renderer();
    if (name == "osmesa") return make_osmesa_renderer();
    throw Error(origin, "unknown renderer backend '" + name + "' (expected auto, cpu or osmesa)");
}

} // namespace sg
