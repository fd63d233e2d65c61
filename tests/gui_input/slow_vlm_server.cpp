// A slow OpenAI-compatible chat server on 127.0.0.1 for the real-input GUI test: every request is
// answered after --latency-ms, a parse with a JSON target and a choose with the first marked id, and
// logged (one line per request as it arrives: "<ms since start> parse|choose") so the test can check
// that a cancelled job sends no further request. Prints its port on stdout (and into --port-file).
//   sg_slow_vlm_server --latency-ms 4000 --log requests.txt [--port-file port.txt]
#include "../fake_vlm_replies.h"

#include <httplib.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

namespace {
std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (argv[i] == name) return argv[i + 1];
    return fallback;
}
} // namespace

int main(int argc, char** argv) {
    std::signal(SIGPIPE, SIG_IGN); // a client that hung up (a cancelled inspector) must not kill us
    const auto latency =
        std::chrono::milliseconds(std::atol(arg(argc, argv, "--latency-ms", "3000").c_str()));
    const std::string log_path = arg(argc, argv, "--log", "");
    const std::string port_file = arg(argc, argv, "--port-file", "");
    const auto start = std::chrono::steady_clock::now();
    std::mutex log_mutex;
    std::ofstream log;
    if (!log_path.empty()) log.open(log_path, std::ios::app);

    httplib::Server server;
    server.new_task_queue = [] { return new httplib::ThreadPool(16); };
    server.Post("/v1/chat/completions", [&](const httplib::Request& req, httplib::Response& res) {
        const std::string id = sgtest::first_marked_id(req.body);
        {
            const std::lock_guard lock(log_mutex);
            const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                std::chrono::steady_clock::now() - start);
            if (log.is_open()) log << ms.count() << ' ' << (id.empty() ? "parse" : "choose") << std::endl;
        }
        std::this_thread::sleep_for(latency);
        res.set_content(
            sgtest::completion(id.empty() ? R"({"Target": "object", "Anchor": []})"
                                          : "Predicted ID: " + id + "\nReason: the first marked object."),
            "application/json");
    });
    const int port = server.bind_to_any_port("127.0.0.1");
    if (port <= 0) {
        std::fprintf(stderr, "sg_slow_vlm_server: cannot bind 127.0.0.1\n");
        return 1;
    }
    if (!port_file.empty()) std::ofstream(port_file) << port << '\n';
    std::printf("%d\n", port);
    std::fflush(stdout);
    server.listen_after_bind();
    return 0;
}
