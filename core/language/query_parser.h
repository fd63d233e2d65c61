#pragma once
// The offline parser: utterance -> QueryStructure (target, relations, viewpoint), by rules over
// tokens, the vocabulary and the scene's labels. No network, no model, deterministic.
#include "language/query_structure.h"

#include <string>
#include <vector>

namespace sg {

QueryStructure parse_query(const std::string& utterance, const std::vector<std::string>& scene_labels);

} // namespace sg
