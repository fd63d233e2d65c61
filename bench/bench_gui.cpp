// Frames per second of the inspector at 200k points under Xvfb (issue [perf]: >= 60). Runs
// `seeground gui --script` on a generated PLY: open it, then the script step "measure_fps" turns the
// 3D view every frame (so every frame renders the points again) and writes the frame times.
#include "bench_common.h"
#include "child_process.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace sg::bench {
namespace {

bool on_path(const std::string& program) {
    return run_child({"sh", "-c", "command -v " + program}).exit_code == 0;
}

void BM_GuiFps(benchmark::State& state, size_t n) {
    if (!on_path("xvfb-run")) {
        state.SkipWithError("skipped: xvfb-run is not installed (apt-get install xvfb xauth)");
        return;
    }
    ScratchDir dir("gui");
    const auto ply = dir.path() / "room.ply";
    write_room_ply(ply, n);
    const auto script = dir.path() / "fps.json.script";
    std::ofstream(script)
        << nlohmann::json{{"steps",
                           {{{"do", "open_scene"}, {"path", ply.string()}},
                            {{"do", "wait"}, {"frames", 10}},
                            {{"do", "measure_fps"}, {"frames", 240}, {"file", "fps.json"}}}}}
               .dump(1);
    nlohmann::json fps;
    for (auto _ : state) {
        const ChildResult r =
            run_child({"xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", SG_SEEGROUND_EXE, "gui", "--script",
                       script.string(), "--screenshots", dir.path().string(), "--timeout", "120"});
        std::ifstream in(dir.path() / "fps.json");
        if (r.exit_code != 0 || !in) {
            state.SkipWithError(("seeground gui failed: " + last_line(r.output)).c_str());
            return;
        }
        fps = nlohmann::json::parse(in);
    }
    state.counters["fps"] = fps.value("fps", 0.0);
    state.counters["median_frame_ms"] = fps.value("median_ms", 0.0);
    state.counters["max_frame_ms"] = fps.value("max_ms", 0.0);
}

[[maybe_unused]] const bool registered = [] {
    once_per_repetition(benchmark::RegisterBenchmark("gui_fps/200000", BM_GuiFps, size_t(200000)), 3);
    return true;
}();

} // namespace
} // namespace sg::bench
