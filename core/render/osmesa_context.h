#pragma once
// A headless OpenGL 3.3 core context on Mesa's software rasteriser: no X server, no GPU.
#include "render/gl_table.h"

#include <memory>
#include <string>

namespace sg {

class OsmesaContext {
  public:
    OsmesaContext(); // throws sg::Error when OSMesa cannot create a core 3.3 context
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    void make_current(); // also sets the thread's GL table
    [[nodiscard]] const GlTable& table() const { return table_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    GlTable table_;
};

} // namespace sg
