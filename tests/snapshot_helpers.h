#pragma once
// Golden-image checks for the test suite (the metric is documented in core/image/snapshot.h:
// at most 0.2 % of pixels may differ by more than 8 levels in any channel).
// SG_UPDATE_GOLDEN=1 rewrites the goldens on purpose (`make update-golden`); a missing golden is
// written and the test fails, so a new golden is always looked at before it is committed.
#include "image/snapshot.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

namespace sg::test {

inline std::filesystem::path golden_dir() {
    return std::filesystem::path(SG_SOURCE_DIR) / "tests" / "golden";
}
inline std::filesystem::path artifacts_dir() {
    return std::filesystem::path(SG_BINARY_DIR) / "test-artifacts";
}

inline void require_matches_golden(const ImageRgb& actual, const std::string& name) {
    const auto golden = golden_dir() / (name + ".png");
    if (const char* u = std::getenv("SG_UPDATE_GOLDEN"); u && std::string(u) == "1") {
        write_png(golden, actual);
        WARN("rewrote golden " << golden);
        return;
    }
    const SnapshotResult r = check_snapshot(actual, golden, artifacts_dir(), {}, ReferenceWrite::WhenMissing);
    INFO(r.message);
    if (r.status == SnapshotStatus::ReferenceWritten)
        FAIL("golden was missing and has been written: " << golden);
    REQUIRE(r.status == SnapshotStatus::Match);
}

} // namespace sg::test
