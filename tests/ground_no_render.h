#pragma once
// The engine's ground() with rendering off: what `seeground eval` runs on boxes-only OLTs.
#include "pipeline/pipeline.h"

namespace sg::test {

inline GroundingTrace ground_no_render(const Scene& scene, const QueryText& query, Agent& agent) {
    GroundingOptions options;
    options.render = false;
    return ground(scene, query, agent, options, nullptr);
}

} // namespace sg::test
