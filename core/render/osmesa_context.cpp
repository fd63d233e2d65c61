#include "render/osmesa_context.h"

#include "util/error.h"

#include <GL/osmesa.h>

#include <vector>

namespace sg {

struct OsmesaContext::Impl {
    OSMesaContext ctx = nullptr;
    // OSMesa needs a default framebuffer even though we render into our own FBOs.
    std::vector<unsigned char> dummy = std::vector<unsigned char>(4 * 4 * 4);
};

OsmesaContext::OsmesaContext() : impl_(std::make_unique<Impl>()) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->ctx) throw Error("OSMesa", "cannot create an OpenGL 3.3 core context");
    make_current();
    table_ =
        load_gl_table([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
    set_current_gl(&table_);
}

OsmesaContext::~OsmesaContext() {
    set_current_gl(nullptr);
    if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OsmesaContext::make_current() {
    if (!OSMesaMakeCurrent(impl_->ctx, impl_->dummy.data(), GL_UNSIGNED_BYTE, 4, 4))
        throw Error("OSMesa", "cannot make the context current");
    if (table_.GetString) set_current_gl(&table_);
}

std::string OsmesaContext::renderer_name() const {
    const auto* s = reinterpret_cast<const char*>(table_.GetString(GL_RENDERER));
    return s ? s : "unknown";
}

} // namespace sg
