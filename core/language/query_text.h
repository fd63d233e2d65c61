#pragma once
// The query as an agent sees it: its words and where it was asked, never its answer (that is
// eval/query.h's GroundTruth, which only the scorer reads).
#include <string>

namespace sg {

struct QueryText {
    std::string id;
    std::string scene_id;
    std::string utterance;
};

} // namespace sg
