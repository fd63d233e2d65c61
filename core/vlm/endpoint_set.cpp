#include "vlm/endpoint_set.h"

#include <algorithm>

namespace sg {

EndpointSet::EndpointSet(std::vector<std::string> urls, size_t limit_each, long rest_ms, long rest_max_ms)
    : urls_(std::move(urls)), limit_(limit_each), rest_ms_(std::max(0L, rest_ms)),
      rest_max_ms_(std::max(rest_ms, rest_max_ms)), state_(urls_.size()) {}

bool EndpointSet::resting(size_t index) const {
    std::lock_guard lock(mutex_);
    return state_[index].rest_until > Clock::now();
}

bool EndpointSet::any_awake() const {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    return std::any_of(state_.begin(), state_.end(), [&](const State& s) { return s.rest_until <= now; });
}

size_t EndpointSet::in_flight(size_t index) const {
    std::lock_guard lock(mutex_);
    return state_[index].in_flight;
}

size_t EndpointSet::acquire(const std::atomic<bool>* cancel) {
    std::unique_lock lock(mutex_);
    for (;;) {
        if (cancel && cancel->load()) return urls_.size();
        const auto now = Clock::now();
        const size_t n = urls_.size();
        size_t best = n;
        bool all_resting = true;
        for (size_t k = 0; k < n; ++k)
            all_resting = all_resting && state_[k].rest_until > now;
        for (size_t step = 0; step < n; ++step) {
            const size_t k = (rotate_ + step) % n;
            if (!has_room(k)) continue;
            if (!all_resting && state_[k].rest_until > now) continue;
            const bool better = best == n || (all_resting ? state_[k].rest_until < state_[best].rest_until
                                                          : state_[k].in_flight < state_[best].in_flight);
            if (better) best = k;
        }
        if (best != n) {
            ++state_[best].in_flight;
            rotate_ = (best + 1) % n;
            return best;
        }
        // Polled as well as notified: a rest ending or a cancel does not signal the condition.
        freed_.wait_for(lock, std::chrono::milliseconds(20));
    }
}

void EndpointSet::release(size_t index, bool connection_failed) {
    {
        std::lock_guard lock(mutex_);
        State& s = state_[index];
        --s.in_flight;
        if (connection_failed) {
            const long ms = std::min<long>(rest_max_ms_, rest_ms_ << std::min(s.failures_in_a_row, 16));
            s.rest_until = Clock::now() + std::chrono::milliseconds(ms);
            ++s.failures_in_a_row;
        } else {
            s.failures_in_a_row = 0;
            s.rest_until = {};
        }
    }
    freed_.notify_all();
}

} // namespace sg
