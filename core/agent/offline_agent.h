#pragma once
// The offline agent: answers both questions of the method by rules, with no network and no model.
// parse(): the rule parser (core/language) finds target, anchors, relations and viewpoint.
// choose(): every candidate is scored on the scene's boxes (and colours, when the scene has points)
// against every relation, and the best total wins. Both steps log an Exchange that says why.
#include "agent/agent.h"
#include "agent/scoring_params.h"
#include "language/query_structure.h"

namespace sg {

class OfflineAgent : public Agent {
  public:
    explicit OfflineAgent(ScoringParams params = {}) : params_(std::move(params)) {}
    [[nodiscard]] std::string name() const override { return "offline"; }
    ParsedQuery parse(const QueryText& query, const std::vector<std::string>& scene_labels,
                      std::vector<Exchange>& log) override;
    Choice choose(const ChoiceContext& context, std::vector<Exchange>& log) override;
    [[nodiscard]] const ScoringParams& params() const { return params_; }

  private:
    ScoringParams params_;
};

// The anchors the engine should place the camera by: the viewpoint's object when the speaker names
// one, else the anchors of view-dependent relations, else every anchor. An anchor of the target's own
// class is spelled exactly like the target, so the engine uses the candidates' centroid instead.
std::vector<std::string> engine_anchors(const QueryStructure& structure,
                                        const std::vector<std::string>& scene_labels);

} // namespace sg
