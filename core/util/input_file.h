#pragma once
// Every reader opens its input through this check first: opening a FIFO without a writer blocks forever,
// a device never ends, and a folder reads as nothing.
#include <filesystem>

namespace sg {

// Throws sg::Error naming the path: "no such file" or "not a regular file (...)". Symlinks are followed.
void require_regular_file(const std::filesystem::path& path);

} // namespace sg
