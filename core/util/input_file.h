#pragma once
// Every reader opens its input through this check first: opening a FIFO without a writer blocks forever,
// a device never ends, and a folder reads as nothing.
#include <cstdint>
#include <filesystem>

namespace sg {

// Throws sg::Error naming the path: "no such file" or "not a regular file (...)". Symlinks are followed.
void require_regular_file(const std::filesystem::path& path);
// Throws sg::Error "<path>: is N MiB, over the limit of M MiB for <what>": every reader bounds what it
// loads, so a wrong file (a disk image passed as a query file) is refused before it fills memory.
void require_size_at_most(const std::filesystem::path& path, uintmax_t max_bytes, const char* what);

} // namespace sg
