#pragma once
// The command-line options that place a camera (--size --fov --back --rise --eye-height --corner
// --placement), parsed and range-checked in one place. Kept apart from options.cpp so the fuzz target
// for these options (fuzz/fuzz_view_options.cpp) links this code and nothing of the renderer.
#include "args.h"
#include "view/strategy.h"

#include <glm/glm.hpp>
#include <string>

namespace sg::app {

// "x,y,z" with three finite numbers; throws sg::Error naming --<option>.
glm::vec3 parse_vec3(const std::string& text, const std::string& option);
// Reads the options above into view, each checked against its range in pipeline/option_limits.h;
// absent options keep view's values.
void apply_view_args(const Args& args, ViewOptions& view);

} // namespace sg::app
