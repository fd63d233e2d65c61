#pragma once
// An agent in front of the job's real agent that refuses to ask anything once the job is cancelled.
// ground() asks an agent twice (parse, then choose) and cannot itself be interrupted; without this a
// job cancelled while its parse request was in flight still sent the choose request. The check runs
// before each question, so a cancelled job sends no further request; the one in flight finishes.
#include "agent/agent.h"

#include <atomic>
#include <exception>

namespace sg::ui {

// Thrown out of ground() to end a cancelled job. Not an sg::Error: ground() records those as a failed
// run and goes on, and a cancel must not look like a result.
struct JobCancelled : std::exception {
    [[nodiscard]] const char* what() const noexcept override { return "the job was cancelled"; }
};

class CancellableAgent final : public Agent {
  public:
    CancellableAgent(Agent& inner, const std::atomic<bool>& cancelled)
        : inner_(inner), cancelled_(cancelled) {}
    [[nodiscard]] std::string name() const override { return inner_.name(); }
    ParsedQuery parse(const QueryText& query, const std::vector<std::string>& scene_labels,
                      std::vector<Exchange>& log) override;
    Choice choose(const ChoiceContext& context, std::vector<Exchange>& log) override;

  private:
    void stop_if_cancelled() const;
    Agent& inner_;
    const std::atomic<bool>& cancelled_;
};

} // namespace sg::ui
