#pragma once
// An agent that answers with a recorded answer: the parse and the chosen id of a results record (or a
// script). ground() still does every other step for real, so the inspector shows the view, markers and
// text the recorded run produced, without a server, a key or a cost. Its name says it is a replay.
#include "agent/agent.h"

#include <optional>
#include <string>
#include <vector>

namespace sg {

struct RecordedAnswer {
    bool has_parse = false; // false: the record kept no parse, so every object is a candidate
    std::string target;
    std::vector<std::string> anchors;
    std::optional<int> chosen_id;
    std::string source; // where the answer was recorded ("results.jsonl:12", "script")
};

class ReplayAgent final : public Agent {
  public:
    explicit ReplayAgent(RecordedAnswer answer) : answer_(std::move(answer)) {}
    [[nodiscard]] std::string name() const override { return "replay"; }
    ParsedQuery parse(const QueryText& query, const std::vector<std::string>& scene_labels,
                      std::vector<Exchange>& log) override;
    Choice choose(const ChoiceContext& context, std::vector<Exchange>& log) override;

  private:
    RecordedAnswer answer_;
};

} // namespace sg
