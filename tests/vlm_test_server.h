#pragma once
// A scripted OpenAI-compatible server for the vlm tests: cpp-httplib on 127.0.0.1, a free port, a
// background thread. Each test supplies the handler; the server records what it received, when, and how
// many requests were in flight at once.
#include "fake_vlm_replies.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sgtest {

struct Received {
    std::string path;
    std::string body;
    httplib::Headers headers;
    std::chrono::steady_clock::time_point at;
    [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(body); }
};

class TestServer {
  public:
    // handler(request, response, index): index counts requests from 0.
    using Handler = std::function<void(const httplib::Request&, httplib::Response&, int)>;

    // port 0: any free port; otherwise that one (a server that comes up where a run found none).
    explicit TestServer(Handler handler, int port = 0) : handler_(std::move(handler)) {
        std::signal(SIGPIPE, SIG_IGN); // a client that hung up must not kill the test process
        server_.Post(R"(/v1/chat/completions)", [this](const httplib::Request& req, httplib::Response& res) {
            const int now = ++in_flight_;
            for (int seen = max_in_flight_.load();
                 now > seen && !max_in_flight_.compare_exchange_weak(seen, now);) {
            }
            int index;
            {
                std::lock_guard lock(mutex_);
                index = int(received_.size());
                received_.push_back({req.path, req.body, req.headers, std::chrono::steady_clock::now()});
            }
            handler_(req, res, index);
            --in_flight_;
        });
        port_ = port > 0 ? (server_.bind_to_port("127.0.0.1", port) ? port : -1)
                         : server_.bind_to_any_port("127.0.0.1");
        if (port_ <= 0) throw std::runtime_error("test server: cannot bind");
        thread_ = std::thread([this] { server_.listen_after_bind(); });
        while (!server_.is_running())
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }

    ~TestServer() {
        stop_waits();
        server_.stop();
        thread_.join();
    }

    [[nodiscard]] std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] std::vector<Received> received() const {
        std::lock_guard lock(mutex_);
        return received_;
    }
    [[nodiscard]] size_t count() const {
        std::lock_guard lock(mutex_);
        return received_.size();
    }
    [[nodiscard]] int max_in_flight() const { return max_in_flight_.load(); }

    // Sleeps like a slow model, but wakes at once when the server shuts down so tests end quickly.
    void wait(std::chrono::milliseconds duration) {
        std::unique_lock lock(wait_mutex_);
        wake_.wait_for(lock, duration, [this] { return stopping_; });
    }
    [[nodiscard]] bool stopping() {
        std::lock_guard lock(wait_mutex_);
        return stopping_;
    }

  private:
    void stop_waits() {
        {
            std::lock_guard lock(wait_mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
    }

    Handler handler_;
    httplib::Server server_;
    std::thread thread_;
    int port_ = 0;
    mutable std::mutex mutex_;
    std::vector<Received> received_;
    std::atomic<int> in_flight_{0};
    std::atomic<int> max_in_flight_{0};
    std::mutex wait_mutex_;
    std::condition_variable wake_;
    bool stopping_ = false;
};

// A fresh temporary folder per test, removed afterwards.
class TempDir {
  public:
    explicit TempDir(const std::string& name) {
        path_ = std::filesystem::temp_directory_path() /
                ("sg-vlm-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  private:
    static int& counter() {
        static int c = 0;
        return c;
    }
    std::filesystem::path path_;
};

// A port nothing listens on: bound without listen() and released, so a connect is refused at once.
inline int unused_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    socklen_t len = sizeof(addr);
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
        throw std::runtime_error("unused_port: cannot bind");
    ::close(fd);
    return ntohs(addr.sin_port);
}

// Reads a whole file as text.
inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// All files under a folder, concatenated: for "the key appears nowhere" checks.
inline std::string slurp_tree(const std::filesystem::path& dir) {
    std::string all;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file()) all += slurp(e.path());
    return all;
}

} // namespace sgtest
