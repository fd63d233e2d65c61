#pragma once
// Atomic file replacement that is also safe when several threads or processes write the same path:
// each writer uses its own temporary name (pid, thread, counter) before the rename, unlike
// write_text_atomic's fixed ".tmp", which two writers would share.
#include <filesystem>
#include <string_view>

namespace sg {

// Creates parent folders; throws sg::Error naming the path. Readers see the old or the new file, never
// a mix; with concurrent writers the last rename wins.
void write_file_atomic_shared(const std::filesystem::path& path, std::string_view bytes);

} // namespace sg
