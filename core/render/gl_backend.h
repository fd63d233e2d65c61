#pragma once
// The GL backend's constructor for make_renderer (core/render/make_renderer.cpp).
#include "render/renderer.h"

#include <memory>

namespace sg {

// A GL renderer on its own offscreen OSMesa context.
std::unique_ptr<Renderer> make_osmesa_renderer();

} // namespace sg
