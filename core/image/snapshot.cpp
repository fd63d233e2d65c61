#include "image/snapshot.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace sg {

ImageDifference compare_images(const ImageRgb& a, const ImageRgb& b, int level) {
    ImageDifference d;
    d.same_size = a.width == b.width && a.height == b.height;
    if (!d.same_size) return d;
    d.diff = ImageRgb(a.width, a.height);
    size_t off = 0;
    d.max_channel_diff = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t *pa = a.at(x, y), *pb = b.at(x, y);
            int m = 0;
            for (int c = 0; c < 3; ++c)
                m = std::max(m, std::abs(int(pa[c]) - int(pb[c])));
            d.max_channel_diff = std::max(d.max_channel_diff, m);
            uint8_t* pd = d.diff.at(x, y);
            if (m > level) {
                ++off;
                pd[0] = 255;
                pd[1] = pd[2] = 0;
            } else {
                const auto g = uint8_t(128 + (int(pa[0]) + pa[1] + pa[2]) / 6);
                pd[0] = pd[1] = pd[2] = g;
            }
        }
    d.fraction_off = a.pixels.empty() ? 0.0 : double(off) / (double(a.width) * a.height);
    return d;
}

SnapshotResult check_snapshot(const ImageRgb& actual, const std::filesystem::path& reference,
                              const std::filesystem::path& artifacts_dir, const SnapshotMetric& metric) {
    SnapshotResult r;
    if (!std::filesystem::exists(reference)) {
        write_png(reference, actual);
        r.status = SnapshotStatus::ReferenceWritten;
        r.message = "no reference image: wrote " + reference.string();
        return r;
    }
    const ImageRgb ref = read_png(reference);
    const ImageDifference d = compare_images(actual, ref, metric.level);
    r.fraction_off = d.fraction_off;
    char line[512];
    if (d.same_size && d.fraction_off <= metric.threshold) {
        r.status = SnapshotStatus::Match;
        std::snprintf(line, sizeof line, "matches %s (%.4f%% of pixels off by > %d, limit %.4f%%)",
                      reference.string().c_str(), 100.0 * d.fraction_off, metric.level,
                      100.0 * metric.threshold);
        r.message = line;
        return r;
    }
    r.status = SnapshotStatus::Mismatch;
    const std::string stem = reference.stem().string();
    r.actual_path = artifacts_dir / (stem + ".actual.png");
    r.diff_path = artifacts_dir / (stem + ".diff.png");
    write_png(r.actual_path, actual);
    if (d.same_size) write_png(r.diff_path, d.diff);
    if (!d.same_size)
        std::snprintf(line, sizeof line, "differs from %s: size %dx%d, reference %dx%d; actual: %s",
                      reference.string().c_str(), actual.width, actual.height, ref.width, ref.height,
                      r.actual_path.string().c_str());
    else
        std::snprintf(line, sizeof line,
                      "differs from %s: %.4f%% of pixels off by > %d (limit %.4f%%); actual: %s, diff: %s",
                      reference.string().c_str(), 100.0 * d.fraction_off, metric.level,
                      100.0 * metric.threshold, r.actual_path.string().c_str(), r.diff_path.string().c_str());
    r.message = line;
    return r;
}

} // namespace sg
