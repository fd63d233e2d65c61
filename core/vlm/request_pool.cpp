#include "vlm/request_pool.h"

namespace sg {

RequestPool::RequestPool(size_t max_in_flight) {
    const size_t n = max_in_flight == 0 ? 1 : max_in_flight;
    workers_.reserve(n);
    for (size_t i = 0; i < n; ++i)
        workers_.emplace_back([this] { work(); });
}

RequestPool::~RequestPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    for (auto& w : workers_)
        w.join();
}

void RequestPool::set_endpoint_limit(const std::string& endpoint, size_t limit) {
    {
        std::lock_guard lock(mutex_);
        limits_[endpoint] = limit;
    }
    changed_.notify_all();
}

std::future<ChatResponse> RequestPool::submit(ChatClient& client, ChatRequest request) {
    return submit(client.config().endpoint(),
                  [&client, request = std::move(request)] { return client.complete(request); });
}

void RequestPool::enqueue(const std::string& endpoint, std::function<void()> run) {
    {
        std::lock_guard lock(mutex_);
        queue_.push_back({endpoint, std::move(run)});
    }
    changed_.notify_one();
}

bool RequestPool::runnable(const Job& job) const {
    auto limit = limits_.find(job.endpoint);
    if (limit == limits_.end() || limit->second == 0) return true;
    auto running = running_.find(job.endpoint);
    return running == running_.end() || running->second < limit->second;
}

void RequestPool::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        // The oldest job whose endpoint has room: one saturated endpoint must not stall the others.
        auto next = queue_.end();
        changed_.wait(lock, [&] {
            for (next = queue_.begin(); next != queue_.end(); ++next)
                if (runnable(*next)) return true;
            return stopping_ && queue_.empty();
        });
        if (next == queue_.end()) return;
        Job job = std::move(*next);
        queue_.erase(next);
        ++running_[job.endpoint];
        lock.unlock();
        job.run(); // packaged_task: exceptions land in the future
        lock.lock();
        --running_[job.endpoint];
        changed_.notify_all(); // a slot opened: a held-back job of this endpoint may run now
    }
}

} // namespace sg
