#include "util/thread_pool.h"

#include <algorithm>
#include <utility>

namespace sg {

ThreadPool::ThreadPool(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i)
        workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_)
        t.join();
}

void ThreadPool::run_tasks() {
    // Tasks are coarse (a band of rows, a chunk of points), so a locked counter costs nothing measurable
    // and keeps error and completion bookkeeping simple. Completion counts finished tasks, not workers,
    // so the caller never waits for a worker the OS has not woken yet.
    std::unique_lock lock(mutex_);
    while (next_ < n_) {
        const size_t i = next_++;
        lock.unlock();
        try {
            (*fn_)(i);
        } catch (...) {
            lock.lock();
            if (!error_) error_ = std::current_exception();
            lock.unlock();
        }
        lock.lock();
        if (++finished_ == n_) done_.notify_one();
    }
}

void ThreadPool::worker_loop() {
    unsigned long seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || epoch_ != seen; });
        if (stop_) return;
        seen = epoch_;
        lock.unlock();
        run_tasks();
        lock.lock();
    }
}

void ThreadPool::parallel_for(size_t n, const std::function<void(size_t)>& fn) {
    if (n == 0) return;
    if (workers_.empty() || n == 1) {
        for (size_t i = 0; i < n; ++i)
            fn(i);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        fn_ = &fn;
        n_ = n;
        next_ = finished_ = 0;
        error_ = nullptr;
        ++epoch_;
    }
    wake_.notify_all();
    run_tasks();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return finished_ == n_; });
    n_ = next_ = 0; // a late worker finds nothing to claim
    fn_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

} // namespace sg
