#pragma once
// Helpers for tests that write their own input files: a temporary folder removed afterwards, and
// byte-level builders for hand-made (and deliberately broken) PLY files.
#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace sg::test {

namespace fs = std::filesystem;

class TempDir {
  public:
    explicit TempDir(const std::string& tag) {
        std::random_device rd;
        path_ = fs::temp_directory_path() /
                ("sg_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    [[nodiscard]] const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& name) const { return path_ / name; }

  private:
    fs::path path_;
};

inline void write_file(const fs::path& path, const std::string& content) {
    fs::create_directories(path.parent_path());
    std::ofstream f(path, std::ios::binary);
    f << content;
}

// Appends scalars in the given byte order, to build binary PLY bodies by hand.
class Bytes {
  public:
    explicit Bytes(std::endian order = std::endian::little) : order_(order) {}
    template <class T> Bytes& put(T value) {
        char b[sizeof(T)];
        std::memcpy(b, &value, sizeof(T));
        if (order_ != std::endian::native) std::reverse(b, b + sizeof(T));
        data_.append(b, sizeof(T));
        return *this;
    }
    [[nodiscard]] const std::string& str() const { return data_; }
    [[nodiscard]] size_t size() const { return data_.size(); }

  private:
    std::endian order_;
    std::string data_;
};

} // namespace sg::test
