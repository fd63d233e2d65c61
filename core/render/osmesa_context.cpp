#include "render/osmesa_context.h"

#include "util/error.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <vector>

namespace sg {

namespace {
// OSMesa's entry points, from the library opened on first use (see CMakeLists.txt for why it is not
// linked). RTLD_LOCAL also keeps its gl* symbols out of the global namespace, where libGL's live.
struct OsmesaApi {
    decltype(&OSMesaCreateContextAttribs) create = nullptr;
    decltype(&OSMesaDestroyContext) destroy = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

const OsmesaApi& osmesa() {
    static OsmesaApi api;
    static std::string error;
    static std::once_flag once;
    std::call_once(once, [] {
        void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            error = std::string("cannot load libOSMesa.so.8 (") + dlerror() +
                    "); install it (apt-get install libosmesa6) or use --renderer cpu";
            return;
        }
        api.create = reinterpret_cast<decltype(api.create)>(dlsym(lib, "OSMesaCreateContextAttribs"));
        api.destroy = reinterpret_cast<decltype(api.destroy)>(dlsym(lib, "OSMesaDestroyContext"));
        api.make_current = reinterpret_cast<decltype(api.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
        api.get_proc = reinterpret_cast<decltype(api.get_proc)>(dlsym(lib, "OSMesaGetProcAddress"));
        if (!api.create || !api.destroy || !api.make_current || !api.get_proc) {
            error = "libOSMesa lacks OSMesaCreateContextAttribs / MakeCurrent / GetProcAddress (too old?)";
            api = {};
        }
    });
    if (!api.create) throw Error("OSMesa", error);
    return api;
}
} // namespace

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
    impl_->ctx = osmesa().create(attribs, nullptr);
    if (!impl_->ctx) throw Error("OSMesa", "cannot create an OpenGL 3.3 core context");
    make_current();
    table_ = load_gl_table([](const char* name) { return reinterpret_cast<void*>(osmesa().get_proc(name)); });
    set_current_gl(&table_);
}

OsmesaContext::~OsmesaContext() {
    set_current_gl(nullptr);
    if (impl_->ctx) osmesa().destroy(impl_->ctx);
}

void OsmesaContext::make_current() {
    if (!osmesa().make_current(impl_->ctx, impl_->dummy.data(), GL_UNSIGNED_BYTE, 4, 4))
        throw Error("OSMesa", "cannot make the context current");
    if (table_.GetString) set_current_gl(&table_);
}

} // namespace sg
