// Peak memory of `seeground render` on a generated PLY of 200k and 1M points (issue [perf]: at most
// 3 x the scene's raw size + 100 MB). The child's own ru_maxrss, so the benchmark's scenes don't count;
// raw size = the binary PLY's size on disk (positions, colours, instance ids).
#include "bench_common.h"
#include "child_process.h"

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

[[maybe_unused]] const bool registered = [] {
    for (size_t n : {200000, 1000000})
        once_per_repetition(
            benchmark::RegisterBenchmark(("peak_memory/render_ply/" + std::to_string(n)).c_str(),
                                         BM_PeakMemoryRender, n),
            3);
    return true;
}();

} // namespace
} // namespace sg::bench
