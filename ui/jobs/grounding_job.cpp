#include "jobs/grounding_job.h"

#include "jobs/cancellable_agent.h"

#include "util/error.h"

namespace sg::ui {

GroundingJob::GroundingJob(JobRequest request)
    : request_(std::move(request)), start_(std::chrono::steady_clock::now()), thread_([this] { work(); }) {}

GroundingJob::~GroundingJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
}

void GroundingJob::work() {
    try {
        std::unique_ptr<Renderer> renderer;
        const bool renders = request_.replay ? request_.replay_renders : request_.options.render;
        if (renders && !cancelled_)
            renderer = request_.make_renderer ? request_.make_renderer() : make_renderer();
        if (request_.replay) { // strategies holds the one view the run used: the replay is its trace
            if (!cancelled_) {
                auto t = std::make_shared<GroundingTrace>(request_.replay(renderer.get()));
                const std::lock_guard lock(mutex_);
                traces_.push_back(std::move(t));
            }
        } else {
            auto made = request_.make_agent();
            CancellableAgent agent(*made, cancelled_);
            for (const ViewStrategy s : request_.strategies) {
                if (cancelled_) break;
                GroundingOptions o = request_.options;
                o.view = s;
                auto t = std::make_shared<GroundingTrace>(
                    ground(*request_.scene, request_.query, agent, o, renderer.get()));
                const std::lock_guard lock(mutex_);
                traces_.push_back(std::move(t));
            }
        }
    } catch (const JobCancelled&) {
        // nothing to record: the inspector has already let go of this job
    } catch (const std::exception& e) {
        const std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    {
        const std::lock_guard lock(mutex_);
        end_ = std::chrono::steady_clock::now();
    }
    finished_ = true;
    if (request_.on_finished) request_.on_finished();
}

std::vector<std::shared_ptr<const GroundingTrace>> GroundingJob::traces() const {
    const std::lock_guard lock(mutex_);
    return traces_;
}

std::string GroundingJob::error() const {
    const std::lock_guard lock(mutex_);
    return error_;
}

double GroundingJob::elapsed_s() const {
    const std::lock_guard lock(mutex_);
    const auto end = finished_ ? end_ : std::chrono::steady_clock::now();
    return std::chrono::duration<double>(end - start_).count();
}

} // namespace sg::ui
