#include "render/gl_table.h"

#include "util/error.h"

#include <string>

namespace sg {

namespace {
thread_local const GlTable* t_current = nullptr;
} // namespace

GlTable load_gl_table(const std::function<void*(const char*)>& get_proc) {
    GlTable t;
#define SG_GL_LOAD(name, type)                                                                               \
    t.name = reinterpret_cast<type>(get_proc("gl" #name));                                                   \
    if (!t.name) throw Error("OpenGL", std::string("the context does not provide gl") + #name);
    SG_GL_FUNCTIONS(SG_GL_LOAD)
#undef SG_GL_LOAD
    return t;
}

GlTable& gl() {
    if (!t_current) throw Error("OpenGL", "no GL context is current on this thread");
    return const_cast<GlTable&>(*t_current);
}

void set_current_gl(const GlTable* table) {
    t_current = table;
}

} // namespace sg
