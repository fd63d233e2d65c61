#pragma once
// Writing one grounding's artifacts: images, spatial text and result.json.
#include "pipeline/pipeline.h"

#include <filesystem>

namespace sg::app {

void write_trace_artifacts(const GroundingTrace& trace, const std::filesystem::path& dir);
// "id 3 (chair)" or "no answer: <why>"
std::string describe_answer(const GroundingTrace& trace, const Scene& scene);

} // namespace sg::app
