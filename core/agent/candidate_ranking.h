#pragma once
// Combining the evidence: each candidate's score is its label fit plus the weighted scores of every
// relation that could be judged. Combining all matched relations, rather than letting the first one
// decide, is what makes "the chair closest to the door on the left" work.
#include "agent/relation_scores.h"
#include "language/query_structure.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sg {

struct RelationEvidence {
    Relation relation;
    std::vector<int> anchor_ids;
    std::vector<float> scores; // per candidate, after negation; empty when not judged
    float weight = 0.0f;       // kind weight x strength
    std::string note;          // why it was skipped, when it was
};

struct CandidateScore {
    int id = -1;
    std::string label;
    float label_score = 0.0f;
    float total = 0.0f;
    std::optional<float> detector_score; // the box's score when a detector gave one
};

struct Ranking {
    std::vector<CandidateScore> candidates; // in the order given
    std::vector<RelationEvidence> evidence;
    int best = -1; // index into candidates
};

Ranking rank_candidates(const std::vector<const Object*>& candidates, const std::vector<float>& label_scores,
                        std::vector<RelationEvidence> evidence, const std::vector<float>& attribute_scores,
                        float label_weight, float log_floor = 0.0f);

nlohmann::json to_json(const Ranking& ranking);
std::string describe(const Ranking& ranking);     // the readable table of the choose exchange
std::string explain_best(const Ranking& ranking); // one line: the pick and what spoke for it

} // namespace sg
