#pragma once
// Matching a free phrase ("night stands", "the couch") to the scene's labels ("nightstand", "sofa").
#include <string>
#include <vector>

namespace sg {

// Scene labels the phrase refers to, best first; empty when nothing matches.
std::vector<std::string> match_labels(const std::string& phrase,
                                      const std::vector<std::string>& scene_labels);

// The same match with how good each one is, so a caller can prefer exact names over kinds-of:
//   1.00 same words ("night stands" / "nightstand")      0.90 synonyms ("couch" / "sofa")
//   0.80 the label is a kind of the phrase ("chair" / "office chair")
//   0.65 the phrase is a kind of the label ("office chair" / "chair")
//   0.60 one typo away ("chiar")                         0.55 related ("desk" / "table")
//   0.50 only when nothing above matches: a sibling ("blackboard" / "whiteboard", both boards) or a
//        label ending in the phrase ("can" / "trash can")
struct LabelScore {
    std::string label;
    float score = 0.0f;
};
std::vector<LabelScore> score_labels(const std::string& phrase, const std::vector<std::string>& scene_labels);

constexpr float kMinLabelScore = 0.5f;

} // namespace sg
