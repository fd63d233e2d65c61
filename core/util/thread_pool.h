#pragma once
// A small persistent pool for the CPU renderer: workers are created once, so a frame pays a wake-up
// (microseconds) instead of thread creation. Tasks are claimed from a shared counter, so a worker the OS
// delays simply takes fewer of them; callers make results independent of who ran which task.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sg {

class ThreadPool {
  public:
    // threads: total, the calling thread included; 0 = std::thread::hardware_concurrency().
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    [[nodiscard]] unsigned size() const { return unsigned(workers_.size()) + 1; }
    // Runs fn(i) for every i in [0, n) on the workers and the calling thread; returns when all are done.
    // The first exception thrown by a task is rethrown here. Not reentrant: one loop at a time.
    void parallel_for(size_t n, const std::function<void(size_t)>& fn);

  private:
    void worker_loop();
    void run_tasks();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(size_t)>* fn_ = nullptr;
    size_t n_ = 0, next_ = 0, finished_ = 0;
    unsigned long epoch_ = 0; // bumped per loop so a sleeping worker knows there is work
    bool stop_ = false;
    std::exception_ptr error_;
};

} // namespace sg
