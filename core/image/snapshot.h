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

enum class SnapshotStatus { Match, Mismatch, ReferenceWritten };

struct SnapshotResult {
    SnapshotStatus status = SnapshotStatus::Mismatch;
    double fraction_off = 0.0;
    std::filesystem::path actual_path, diff_path; // written on mismatch
    std::string message;                          // one line for the user
};

// Compares with the PNG at `reference`; when it does not exist, writes `actual` there. On mismatch writes
// `<stem>.actual.png` and `<stem>.diff.png` into `artifacts_dir`.
SnapshotResult check_snapshot(const ImageRgb& actual, const std::filesystem::path& reference,
                              const std::filesystem::path& artifacts_dir, const SnapshotMetric& metric = {});

} // namespace sg
