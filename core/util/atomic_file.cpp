#include "util/atomic_file.h"

#include "util/error.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <thread>

namespace sg {

void write_file_atomic_shared(const std::filesystem::path& path, std::string_view bytes) {
    static std::atomic<unsigned> counter{0};
    std::string name = path.filename().string();
    name += ".tmp.";
    name += std::to_string(::getpid());
    name += '.';
    name += std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()) % 1000000);
    name += '.';
    name += std::to_string(counter++);
    const auto tmp = path.parent_path() / ("." + name);
    std::error_code ec;
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) throw Error(path.parent_path().string(), "cannot create folder: " + ec.message());
    }
    {
        std::ofstream f(tmp, std::ios::binary);
        if (!f) throw Error(tmp.string(), "cannot open for writing");
        f.write(bytes.data(), std::streamsize(bytes.size()));
        f.flush();
        if (!f) {
            f.close();
            std::filesystem::remove(tmp, ec);
            throw Error(tmp.string(), "write failed");
        }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(path.string(), "cannot rename into place: " + ec.message());
    }
}

} // namespace sg
