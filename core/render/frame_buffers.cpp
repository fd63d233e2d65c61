#include "render/frame_buffers.h"

#include <mutex>

namespace sg::frame_buffers {

namespace {
// Enough for every frame of a 16-in-flight run; a few more frames than that just go back to malloc.
constexpr size_t kKeep = 24;
constexpr size_t kMinBytes = 256 * 1024; // small images are cheap to allocate: not worth holding

template <class T> class Shelf {
  public:
    std::vector<T> take(size_t n) {
        std::vector<T> v;
        {
            std::lock_guard lock(mutex_);
            // The most recently recycled buffer that is big enough: the likeliest to be in cache.
            for (size_t i = kept_.size(); i-- > 0;)
                if (kept_[i].capacity() >= n) {
                    v = std::move(kept_[i]);
                    kept_.erase(kept_.begin() + std::ptrdiff_t(i));
                    break;
                }
        }
        v.resize(n); // no fill when the size is unchanged, which is the usual case
        return v;
    }
    void put(std::vector<T>&& v) {
        if (v.capacity() * sizeof(T) < kMinBytes) return;
        std::lock_guard lock(mutex_);
        if (kept_.size() < kKeep) kept_.push_back(std::move(v));
    }

  private:
    std::mutex mutex_;
    std::vector<std::vector<T>> kept_;
};

Shelf<uint8_t>& bytes() {
    static Shelf<uint8_t> shelf;
    return shelf;
}
Shelf<float>& floats() {
    static Shelf<float> shelf;
    return shelf;
}
} // namespace

std::vector<uint8_t> take_bytes(size_t n) {
    return bytes().take(n);
}
std::vector<float> take_floats(size_t n) {
    return floats().take(n);
}
void recycle(std::vector<uint8_t>&& buffer) {
    bytes().put(std::move(buffer));
}
void recycle(std::vector<float>&& buffer) {
    floats().put(std::move(buffer));
}

} // namespace sg::frame_buffers
