#pragma once
// Replicas of one model behind several base URLs: each request goes to the least busy endpoint that
// has room under its own in-flight limit, and an endpoint whose connections fail (or that answers 5xx)
// is rested (skipped) for a while, so the others carry the run until it comes back.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

namespace sg {

class EndpointSet {
  public:
    using Clock = std::chrono::steady_clock;

    // limit_each: requests in flight per endpoint (0: no limit). rest_ms: the first rest after a
    // connection failure; each further failure in a row doubles it, up to rest_max_ms.
    EndpointSet(std::vector<std::string> urls, size_t limit_each, long rest_ms, long rest_max_ms);

    // Blocks until an endpoint has room and returns its index. Resting endpoints are used only when
    // every endpoint rests (then the one whose rest ends first: the request is the probe). Returns
    // size() when cancel is set while waiting.
    size_t acquire(const std::atomic<bool>* cancel);
    // connection_failed (or a 5xx answer): rest the endpoint; otherwise it answered and any rest ends.
    void release(size_t index, bool connection_failed);

    [[nodiscard]] size_t size() const { return urls_.size(); }
    [[nodiscard]] const std::string& url(size_t index) const { return urls_[index]; }
    [[nodiscard]] bool resting(size_t index) const; // for tests and messages
    [[nodiscard]] size_t in_flight(size_t index) const;
    [[nodiscard]] bool any_awake() const; // some endpoint is not resting

  private:
    struct State {
        size_t in_flight = 0;
        int failures_in_a_row = 0;
        Clock::time_point rest_until{};
    };
    bool has_room(size_t i) const { return limit_ == 0 || state_[i].in_flight < limit_; }

    std::vector<std::string> urls_;
    size_t limit_;
    long rest_ms_, rest_max_ms_;
    mutable std::mutex mutex_;
    std::condition_variable freed_;
    std::vector<State> state_;
    size_t rotate_ = 0; // ties go round the endpoints, not always to the first
};

} // namespace sg
