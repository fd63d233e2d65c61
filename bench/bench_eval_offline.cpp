// Offline evaluation of the 4818 Nr3D dev queries against the predicted OLT boxes (issue [perf]:
// <= 30 s wall with the boxes-only render + visibility per query, <= 3 s with rendering off). Needs
// the shared datasets ($SG_DATASETS, default /work/shared/datasets); skipped with a message without.
#include "bench_common.h"
#include "eval_command.h"

#include <cstdlib>
#include <thread>

namespace sg::bench {
namespace {

std::filesystem::path datasets() {
    const char* env = std::getenv("SG_DATASETS");
    return env && *env ? std::filesystem::path(env) : std::filesystem::path("/work/shared/datasets");
}

void BM_EvalOffline(benchmark::State& state, bool render) {
    const auto queries = datasets() / "queries" / "nr3d_val_dev.jsonl";
    const auto olt = datasets() / "olt" / "nr3d" / "pred";
    if (!std::filesystem::exists(queries) || !std::filesystem::is_directory(olt)) {
        state.SkipWithError(
            ("skipped: no " + queries.string() + " / " + olt.string() + " (set SG_DATASETS)").c_str());
        return;
    }
    ScratchDir dir("eval");
    const std::string jobs = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::string> common;
    if (render) common.push_back("--render");
    EvalRun run;
    int k = 0;
    for (auto _ : state) {
        // A fresh --out each time: eval refuses to write over an earlier run's results.
        const auto out = dir.path() / ("out" + std::to_string(k++));
        run = run_eval(queries, olt, {"--agent", "offline", "--jobs", jobs, "--out", out.string()}, common,
                       true);
        if (run.result.exit_code != 0) {
            state.SkipWithError(("seeground eval failed: " + last_line(run.result.output)).c_str());
            return;
        }
    }
    state.counters["queries"] = double(count_lines(queries));
    state.counters["wall_s"] = run.result.wall_s;
    state.counters["new_interface"] = run.new_interface ? 1.0 : 0.0;
}

[[maybe_unused]] const bool registered = [] {
    once_per_repetition(benchmark::RegisterBenchmark("eval_nr3d_dev/render", BM_EvalOffline, true), 3);
    once_per_repetition(benchmark::RegisterBenchmark("eval_nr3d_dev/no_render", BM_EvalOffline, false), 3);
    return true;
}();

} // namespace
} // namespace sg::bench
