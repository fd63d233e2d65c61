#pragma once
// Runs requests concurrently with a bound on how many are in flight, overall and per endpoint, so a
// batch evaluation can keep a server busy without flooding it (or a rate-limited API).
#include "vlm/chat_client.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace sg {

class RequestPool {
  public:
    // max_in_flight worker threads; 0 is taken as 1.
    explicit RequestPool(size_t max_in_flight);
    // Finishes every job already submitted, then joins the workers.
    ~RequestPool();
    RequestPool(const RequestPool&) = delete;
    RequestPool& operator=(const RequestPool&) = delete;

    // At most `limit` jobs for this endpoint run at once (0: no limit beyond the pool's own).
    void set_endpoint_limit(const std::string& endpoint, size_t limit);

    // Runs job on a worker once both limits allow; its result or exception arrives through the future.
    template <class F>
    auto submit(const std::string& endpoint, F job) -> std::future<std::invoke_result_t<F>> {
        using R = std::invoke_result_t<F>;
        auto task = std::make_shared<std::packaged_task<R()>>(std::move(job));
        auto future = task->get_future();
        enqueue(endpoint, [task] { (*task)(); });
        return future;
    }
    // A chat request on client's endpoint; the client must outlive the future.
    std::future<ChatResponse> submit(ChatClient& client, ChatRequest request);

    [[nodiscard]] size_t max_in_flight() const { return workers_.size(); }

  private:
    struct Job {
        std::string endpoint;
        std::function<void()> run;
    };
    void enqueue(const std::string& endpoint, std::function<void()> run);
    void work();
    bool runnable(const Job& job) const; // called with mutex_ held

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> queue_;
    std::map<std::string, size_t> limits_;
    std::map<std::string, size_t> running_;
    bool stopping_ = false;
    std::vector<std::thread> workers_;
};

} // namespace sg
