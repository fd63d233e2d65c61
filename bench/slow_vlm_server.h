#pragma once
// An OpenAI-compatible chat server on 127.0.0.1 that answers every request after a fixed latency, for
// the evaluation-throughput benchmark: a parse answer (a JSON target) or, for a choose request, the
// first id of its "Marked object ids:" line, so no corrective turn is ever needed. Counts requests and
// the most it had in flight at once.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace sg::bench {

class SlowVlmServer {
  public:
    explicit SlowVlmServer(std::chrono::milliseconds latency);
    ~SlowVlmServer();
    SlowVlmServer(const SlowVlmServer&) = delete;
    SlowVlmServer& operator=(const SlowVlmServer&) = delete;

    [[nodiscard]] std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
    [[nodiscard]] int requests() const { return requests_.load(); }
    [[nodiscard]] int max_in_flight() const { return max_in_flight_.load(); }

  private:
    httplib::Server server_;
    std::thread thread_;
    int port_ = 0;
    std::atomic<int> requests_{0}, in_flight_{0}, max_in_flight_{0};
};

} // namespace sg::bench
