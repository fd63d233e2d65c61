#pragma once
// Matching a free phrase ("night stands", "the couch") to the scene's labels ("nightstand", "sofa").
#include <string>
#include <vector>

namespace sg {

// Scene labels the phrase refers to, best first; empty when nothing matches.
std::vector<std::string> match_labels(const std::string& phrase,
                                      const std::vector<std::string>& scene_labels);

} // namespace sg
