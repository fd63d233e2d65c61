// Compiled only by the `layering_is_enforced` test, which passes when this fails to compile: the scene
// module does not link the renderer, so the renderer's headers must be out of its reach.
#include "render/renderer.h"
