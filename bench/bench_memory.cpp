// Peak memory of `seeground render` on a generated PLY of 200k and 1M points (issue [perf]: at most
// 3 x the scene's raw size + 100 MB). The child's own ru_maxrss, so the benchmark's scenes don't count;
// raw size = the binary PLY's size on disk (positions, colours, instance ids).
#include "bench_common.h"
#include "child_process.h"

#include <fstream>

namespace sg::bench {
namespace {

void BM_PeakMemoryRender(benchmark::State& state, size_t n) {
    ScratchDir dir("memory");
    const auto ply = dir.path() / "room.ply";
    const double raw_mb = double(write_room_ply(ply, n)) / (1024.0 * 1024.0);
    ChildResult r;
    for (auto _ : state) {
        r = run_child({SG_SEEGROUND_EXE, "render", ply.string(), "-o", (dir.path() / "out.png").string()});
        if (r.exit_code != 0) {
            state.SkipWithError(("seeground render failed: " + last_line(r.output)).c_str());
            return;
        }
    }
    state.counters["peak_mb"] = r.peak_rss_mb;
    state.counters["raw_mb"] = raw_mb;
    state.counters["limit_mb"] = 3.0 * raw_mb + 100.0;
}

// A text PLY of 131-sided polygons: the triangles kept (12 bytes each) dominate, and the file is read
// whole, so the bound is the file plus what is kept. Grown by doubling, the triangle vector peaked at
// twice what it kept.
void BM_PeakMemoryAsciiPolygons(benchmark::State& state) {
    ScratchDir dir("memory_ascii");
    const auto ply = dir.path() / "polygons.ply";
    constexpr size_t vertices = 1000, faces = 80000, sides = 131;
    {
        std::ofstream f(ply);
        f << "ply\nformat ascii 1.0\nelement vertex " << vertices
          << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << faces
          << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (size_t i = 0; i < vertices; ++i)
            f << i % 7 << ' ' << i % 11 << ' ' << i % 13 << '\n';
        std::string polygon = std::to_string(sides);
        for (size_t i = 0; i < sides; ++i)
            polygon += ' ' + std::to_string(i % vertices);
        for (size_t i = 0; i < faces; ++i)
            f << polygon << '\n';
    }
    const double file_mb = double(std::filesystem::file_size(ply)) / (1024.0 * 1024.0);
    const double kept_mb = double(faces * (sides - 2) * 12 + vertices * 12) / (1024.0 * 1024.0);
    ChildResult r;
    for (auto _ : state) {
        r = run_child({SG_SEEGROUND_EXE, "info", ply.string()});
        if (r.exit_code != 0) {
            state.SkipWithError(("seeground info failed: " + last_line(r.output)).c_str());
            return;
        }
    }
    state.counters["peak_mb"] = r.peak_rss_mb;
    state.counters["raw_mb"] = kept_mb;
    state.counters["limit_mb"] = file_mb + 1.25 * kept_mb + 30.0;
}

[[maybe_unused]] const bool registered = [] {
    once_per_repetition(
        benchmark::RegisterBenchmark("peak_memory/info_ascii_polygons", BM_PeakMemoryAsciiPolygons), 3);
    for (size_t n : {200000, 1000000})
        once_per_repetition(
            benchmark::RegisterBenchmark(("peak_memory/render_ply/" + std::to_string(n)).c_str(),
                                         BM_PeakMemoryRender, n),
            3);
    return true;
}();

} // namespace
} // namespace sg::bench
