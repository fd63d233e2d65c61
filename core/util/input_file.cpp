#include "util/input_file.h"

#include "util/error.h"

namespace sg {

void require_regular_file(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status s = fs::status(path, ec);
    if (!fs::exists(s)) throw Error(path.string(), "no such file");
    if (fs::is_regular_file(s)) return;
    const char* kind = fs::is_directory(s)                                ? "a folder"
                       : fs::is_fifo(s)                                   ? "a FIFO (named pipe)"
                       : fs::is_socket(s)                                 ? "a socket"
                       : fs::is_character_file(s) || fs::is_block_file(s) ? "a device"
                                                                          : "not a plain file";
    throw Error(path.string(), std::string("is ") + kind + ", not a regular file");
}

void require_size_at_most(const std::filesystem::path& path, uintmax_t max_bytes, const char* what) {
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size <= max_bytes) return; // not sized (a FIFO was refused before): the reader's own error
    auto mib = [](uintmax_t b) {
        return b >= (uintmax_t(1) << 20) ? std::to_string(b >> 20) + " MiB" : std::to_string(b) + " bytes";
    };
    throw Error(path.string(), "is " + mib(size) + ", over the limit of " + mib(max_bytes) + " for " + what);
}

} // namespace sg
