#pragma once
// The command line's settings (pipeline/grounding_settings.h) read into the engine's options, each
// parsed and range-checked by its row. Kept apart from options.cpp so the fuzz target for these options
// (fuzz/fuzz_view_options.cpp) links this code and nothing of the renderer.
#include "args.h"
#include "pipeline/pipeline.h"
#include "view/strategy.h"

#include <glm/glm.hpp>
#include <string>

namespace sg::app {

// "x,y,z" with three finite numbers; throws sg::Error naming --<option>.
glm::vec3 parse_vec3(const std::string& text, const std::string& option);
// Every setting given on the command line, each checked as it is read; absent ones keep their values.
void apply_settings(const Args& args, GroundingOptions& options);
// The same for the camera's settings alone.
void apply_view_args(const Args& args, ViewOptions& view);

} // namespace sg::app
