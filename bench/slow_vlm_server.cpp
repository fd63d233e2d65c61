#include "slow_vlm_server.h"

#include "fake_vlm_replies.h"

#include <csignal>
#include <stdexcept>

namespace sg::bench {

SlowVlmServer::SlowVlmServer(std::chrono::milliseconds latency) {
    std::signal(SIGPIPE, SIG_IGN); // a client that hung up must not kill the benchmark
    // One thread per connection in flight: the default pool (8 threads) would cap C = 16 at 8, and a
    // kept-alive connection holds its thread between requests.
    server_.new_task_queue = [] { return new httplib::ThreadPool(64); };
    // Headers and body leave in two writes; with Nagle on, the body waits for the client's delayed ACK
    // (40 ms on Linux), so each answer would come L + 40 ms late. Servers such as vLLM's set it too.
    server_.set_tcp_nodelay(true);
    server_.Post(
        "/v1/chat/completions", [this, latency](const httplib::Request& req, httplib::Response& res) {
            const int now = ++in_flight_;
            for (int seen = max_in_flight_.load();
                 now > seen && !max_in_flight_.compare_exchange_weak(seen, now);) {
            }
            ++requests_;
            std::this_thread::sleep_for(latency);
            const std::string id = sgtest::first_marked_id(req.body);
            res.set_content(
                sgtest::completion(id.empty() ? R"({"Target": "object", "Anchor": []})"
                                              : "Predicted ID: " + id + "\nReason: the first marked object."),
                "application/json");
            --in_flight_;
        });
    port_ = server_.bind_to_any_port("127.0.0.1");
    if (port_ <= 0) throw std::runtime_error("slow vlm server: cannot bind");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

SlowVlmServer::~SlowVlmServer() {
    server_.stop();
    thread_.join();
}

} // namespace sg::bench
