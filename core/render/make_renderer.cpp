// Backend selection by name (the chain "auto" follows is documented in render/renderer.h).
#include "render/gl_backend.h"
#include "util/error.h"

namespace sg {

std::unique_ptr<Renderer> make_renderer(const std::string& backend) {
    if (backend != "auto" && backend != "osmesa")
        throw Error("--backend", "unknown renderer backend '" + backend + "' (expected auto or osmesa)");
    return make_osmesa_renderer();
}

} // namespace sg
