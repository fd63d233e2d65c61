#include "image/snapshot.h"

#include "util/error.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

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

namespace {
namespace fs = std::filesystem;

fs::path folder_of(const fs::path& p) {
    return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// Returns the names of the files removed, for the message.
std::string remove_stale_artifacts(const fs::path& reference, const fs::path& artifacts_dir) {
    std::string removed;
    const std::string stem = reference.stem().string();
    for (const fs::path& dir : {artifacts_dir, folder_of(reference)})
        for (const char* suffix : {".actual.png", ".diff.png"}) {
            std::error_code ec;
            const fs::path p = dir / (stem + suffix);
            if (fs::is_regular_file(p, ec) && fs::remove(p, ec))
                removed += (removed.empty() ? "" : ", ") + p.string();
        }
    return removed.empty() ? "" : "; removed stale " + removed;
}

void write_reference(const fs::path& reference, const ImageRgb& actual) {
    if (!fs::is_directory(folder_of(reference)))
        throw Error(reference.string(), "its folder " + folder_of(reference).string() +
                                            " does not exist (a typo in the path?); create it first");
    write_png(reference, actual);
}

std::string xml_escaped(const std::string& s) {
    std::string out;
    for (const char c : s)
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            // XML 1.0 has no control characters but tab and newline.
            out += (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') ? '?' : c;
        }
    return out;
}
} // namespace

SnapshotResult check_snapshot(const ImageRgb& actual, const std::filesystem::path& reference,
                              const std::filesystem::path& artifacts_dir, const SnapshotMetric& metric,
                              ReferenceWrite write) {
    SnapshotResult r;
    if (!fs::exists(reference)) {
        if (write == ReferenceWrite::Never) {
            r.status = SnapshotStatus::ReferenceMissing;
            r.message = "no reference image " + reference.string();
            return r;
        }
        write_reference(reference, actual);
        r.status = SnapshotStatus::ReferenceWritten;
        r.message = "no reference image: wrote " + reference.string() +
                    remove_stale_artifacts(reference, artifacts_dir);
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
        r.message = line + remove_stale_artifacts(reference, artifacts_dir);
        return r;
    }
    if (write == ReferenceWrite::Update) {
        write_reference(reference, actual);
        r.status = SnapshotStatus::ReferenceWritten;
        std::snprintf(line, sizeof line, "updated %s (%.4f%% of pixels were off by > %d)",
                      reference.string().c_str(), 100.0 * d.fraction_off, metric.level);
        r.message = line + remove_stale_artifacts(reference, artifacts_dir);
        return r;
    }
    r.status = SnapshotStatus::Mismatch;
    remove_stale_artifacts(reference, artifacts_dir); // a diff of an earlier size must not outlive it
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

void write_junit_report(const std::filesystem::path& file, const std::string& name,
                        const SnapshotResult* result, const std::string& error) {
    const bool failed = result && result->status == SnapshotStatus::Mismatch;
    const bool errored = !error.empty() || !result || result->status == SnapshotStatus::ReferenceMissing;
    std::string body;
    if (errored) {
        const std::string why = !error.empty() ? error : result ? result->message : "no check ran";
        body = "      <error message=\"" + xml_escaped(why) + "\"/>\n";
    } else if (failed) {
        char share[64];
        std::snprintf(share, sizeof share, "%.4f%% of pixels differ", 100.0 * result->fraction_off);
        body = "      <failure message=\"" + std::string(share) + "\">" + xml_escaped(result->message) +
               "</failure>\n";
    } else {
        body = "      <system-out>" + xml_escaped(result->message) + "</system-out>\n";
    }
    std::ofstream f(file, std::ios::binary);
    if (!f) throw Error(file.string(), "cannot open the JUnit report for writing");
    f << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites>\n  <testsuite name=\"seeground snapshot\" tests=\"1\" failures=\"" << (failed ? 1 : 0)
      << "\" errors=\"" << (errored ? 1 : 0) << "\">\n    <testcase classname=\"seeground.snapshot\" name=\""
      << xml_escaped(name) << "\">\n"
      << body << "    </testcase>\n  </testsuite>\n</testsuites>\n";
    if (!f) throw Error(file.string(), "write failed");
}

} // namespace sg
