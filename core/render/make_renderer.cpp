// Backend selection by name (the chain "auto" follows is documented in render/renderer.h).
#include "render/cpu_renderer.h"
#include "render/gl_backend.h"
#include "util/error.h"

namespace sg {

std::unique_ptr<Renderer> make_renderer(const std::string& backend) {
    if (backend == "cpu") return make_cpu_renderer();
    if (backend == "auto" || backend == "osmesa") return make_osmesa_renderer();
    throw Error("--backend", "unknown renderer backend '" + backend + "' (expected auto, cpu or osmesa)");
}

} // namespace sg
