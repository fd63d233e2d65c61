#pragma once
// Image regression checks, shared by the test suite and `--reference` on the CLI.
// Metric: the share of pixels whose largest channel difference exceeds `level` (default 8 of 255).
// A check passes when that share is at most `threshold` (default 0.002, i.e. 0.2 % of the pixels).
#include "image/image.h"

#include <filesystem>
#include <string>

namespace sg {

struct SnapshotMetric {
    int level = 8;
    double threshold = 0.002;
};

struct ImageDifference {
    bool same_size = false;
    double fraction_off = 1.0; // share of pixels off by more than the level
    int max_channel_diff = 255;
    ImageRgb diff; // actual dimmed to grey, differing pixels in red
};

ImageDifference compare_images(const ImageRgb& actual, const ImageRgb& reference, int level = 8);

enum class SnapshotStatus { Match, Mismatch, ReferenceWritten, ReferenceMissing };

// When check_snapshot may write the reference. Never is the default: a golden that was never committed, or
// a typo in its path, must fail a check rather than pass it by writing itself.
enum class ReferenceWrite {
    Never,       // a missing reference is ReferenceMissing
    WhenMissing, // the test suite's goldens: written, and the test fails so the new one gets looked at
    Update,      // --update-reference: written when missing or different
};

struct SnapshotResult {
    SnapshotStatus status = SnapshotStatus::Mismatch;
    double fraction_off = 0.0;
    std::filesystem::path actual_path, diff_path; // written on mismatch
    std::string message;                          // one line for the user
};

// Compares with the PNG at `reference`. On mismatch writes `<stem>.actual.png` and `<stem>.diff.png` into
// `artifacts_dir`; on a match (or an update) removes stale ones there and beside the reference, so no earlier
// failure's images are taken for this run's. A reference is never written into a folder that does not exist
// (an Error: its path is likely a typo).
SnapshotResult check_snapshot(const ImageRgb& actual, const std::filesystem::path& reference,
                              const std::filesystem::path& artifacts_dir, const SnapshotMetric& metric = {},
                              ReferenceWrite write = ReferenceWrite::Never);

// A JUnit XML report of one check (a testsuite with one testcase, `name`), for CI systems that collect test
// reports: a Mismatch is a <failure> whose message has the share of pixels off, a missing reference or an
// `error` (non-empty: the check could not run) an <error>.
void write_junit_report(const std::filesystem::path& file, const std::string& name,
                        const SnapshotResult* result, const std::string& error = {});

} // namespace sg
