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

} // namespace sg
