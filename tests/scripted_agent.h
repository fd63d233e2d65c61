#pragma once
// An agent whose answers the test sets in advance: it checks the pipeline, not an agent's judgement.
#include "agent/agent.h"

namespace sg::test {

class ScriptedAgent : public Agent {
  public:
    ParsedQuery parse_answer;
    std::optional<int> choose_answer;
    ChoiceContext* last_context = nullptr; // not owned; valid only inside choose()
    std::vector<int> seen_marked_ids, seen_candidates, seen_anchors;
    bool saw_image = false;

    [[nodiscard]] std::string name() const override { return "scripted"; }
    ParsedQuery parse(const QueryText&, const std::vector<std::string>&,
                      std::vector<Exchange>& log) override {
        log.push_back({"parse", "scripted", parse_answer.target, 0.0, 1, {}});
        return parse_answer;
    }
    Choice choose(const ChoiceContext& c, std::vector<Exchange>& log) override {
        seen_marked_ids = c.marked_ids;
        seen_candidates = c.candidate_ids;
        seen_anchors = c.anchor_ids;
        saw_image = c.image != nullptr && !c.image->empty();
        log.push_back({"choose", "scripted", "", 0.0, 1, {}});
        return {choose_answer, "scripted"};
    }
};

} // namespace sg::test
