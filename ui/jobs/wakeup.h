#pragma once
// Lets worker threads wake the inspector's loop out of its idle wait (glfwPostEmptyEvent) the moment a
// job or a load is done, instead of at the next timeout. close() before the window system goes away:
// a worker left running at exit must not call into a terminated GLFW.
#include <functional>
#include <mutex>

namespace sg::ui {

class Wakeup {
  public:
    explicit Wakeup(std::function<void()> post) : post_(std::move(post)) {}
    void wake() {
        const std::lock_guard lock(mutex_);
        if (post_) post_();
    }
    void close() {
        const std::lock_guard lock(mutex_);
        post_ = nullptr;
    }

  private:
    std::mutex mutex_;
    std::function<void()> post_;
};

} // namespace sg::ui
