#pragma once
// Writing one grounding's artifacts: images, spatial text and result.json.
#include "pipeline/pipeline.h"

#include <filesystem>

namespace sg::app {

// extra: fields added to result.json beside the trace's own (the profile the run used).
void write_trace_artifacts(const GroundingTrace& trace, const std::filesystem::path& dir,
                           const nlohmann::json& extra = nlohmann::json::object());
// "id 3 (chair)" or "no answer: <why>"
std::string describe_answer(const GroundingTrace& trace, const Scene& scene);

} // namespace sg::app
