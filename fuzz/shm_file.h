#pragma once
// For readers that only take a path (the query-file readers of core/eval, which these targets must not
// change): each input is written to one file per process in /dev/shm, a RAM disk, and read back from
// there, so a run costs a write rather than a disk round trip.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace sgfuzz {

inline std::filesystem::path write_scratch(const char* name, const uint8_t* data, size_t size) {
    static const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm")
                                                 ? std::filesystem::path("/dev/shm")
                                                 : std::filesystem::temp_directory_path();
    const auto path = dir / ("seeground-fuzz-" + std::to_string(getpid()) + "-" + name);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) __builtin_trap(); // the harness itself is broken; finding nothing would be a lie
    if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
    std::fclose(f);
    return path;
}

} // namespace sgfuzz
