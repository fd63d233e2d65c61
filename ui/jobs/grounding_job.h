#pragma once
// ground() on a worker thread with its own headless (OSMesa) renderer, so the window never waits for
// a render or a VLM. One job runs one query under one or more view strategies (Compare runs all five).
// ground() cannot be interrupted: cancel() marks the job, its agent refuses every further question
// (CancellableAgent) and no further strategy starts, so a cancelled job sends no request after the
// cancel; one already in flight finishes in the background and the inspector drops what it returns.
//
// Handoff: the UI thread owns the GroundingJob and only reads it through the locked accessors below;
// the worker owns the agent and the renderer and touches nothing of the UI. A job whose thread outlives
// the UI (a request in flight at exit) is deliberately leaked, never destroyed under it.
#include "pipeline/pipeline.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sg::ui {

struct JobRequest {
    std::string kind; // "run" or "compare": what the inspector does with the traces
    std::shared_ptr<const Scene> scene;
    QueryText query;
    GroundingOptions options;
    std::vector<ViewStrategy> strategies;                     // one trace per entry, in this order
    std::function<std::unique_ptr<Agent>()> make_agent;       // called on the worker thread
    std::function<std::unique_ptr<Renderer>()> make_renderer; // default: make_renderer() (OSMesa)
    std::function<void()> on_finished; // on the worker, after finished() turns true: wakes the UI loop
    // Set: a recorded case replayed as its run grounded it (eval/replay.h) instead of ground() with the
    // fields above; one trace. Called on the worker with its renderer (null when the run did not render).
    std::function<GroundingTrace(Renderer*)> replay;
    bool replay_renders = false;
};

class GroundingJob {
  public:
    explicit GroundingJob(JobRequest request);
    ~GroundingJob(); // cancels and waits for the thread
    GroundingJob(const GroundingJob&) = delete;
    GroundingJob& operator=(const GroundingJob&) = delete;

    void cancel() { cancelled_ = true; }
    [[nodiscard]] bool cancelled() const { return cancelled_; }
    [[nodiscard]] bool finished() const { return finished_; }
    [[nodiscard]] const JobRequest& request() const { return request_; }
    [[nodiscard]] size_t total() const { return request_.strategies.size(); }
    [[nodiscard]] std::vector<std::shared_ptr<const GroundingTrace>> traces() const;
    [[nodiscard]] std::string error() const; // empty unless the job failed (agent, renderer, engine)
    [[nodiscard]] double elapsed_s() const;

  private:
    void work();
    JobRequest request_;
    std::atomic<bool> cancelled_{false}, finished_{false};
    mutable std::mutex mutex_;
    std::vector<std::shared_ptr<const GroundingTrace>> traces_;
    std::string error_;
    std::chrono::steady_clock::time_point start_, end_;
    std::thread thread_; // last: starts after every other member exists
};

} // namespace sg::ui
