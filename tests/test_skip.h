#pragma once
// Skipping a test whose resource is missing. Catch2 2 has no skip, so the test prints a marker and
// returns; ctest reads the marker (SKIP_REGULAR_EXPRESSION in CMakeLists.txt) and reports "Skipped",
// not a pass.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#define SG_SKIP_TEST(reason)                                                                                 \
    do {                                                                                                     \
        WARN("SKIPPED: " << reason);                                                                         \
        return;                                                                                              \
    } while (false)

namespace sg::test {

// ../shared/datasets beside the checkout; SG_SHARED_DATASETS names another folder (a missing one makes
// the tests that need it skip).
inline std::filesystem::path shared_datasets() {
    if (const char* d = std::getenv("SG_SHARED_DATASETS"); d && *d) return d;
    return std::filesystem::path(SG_SOURCE_DIR) / ".." / "shared" / "datasets";
}

} // namespace sg::test
