#pragma once
// What the benchmark files share: the test scenes and how a benchmark reports its numbers.
// bench/run_bench.sh reads the JSON output and prints the table of issue [perf].
#include "scene/scene.h"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace sg::bench {

// The procedural room sampled to about n points on its surfaces, no mesh. Built once per process per
// n: the 1M-point room takes longer to make than to render.
const Scene& room_with_points(size_t n);

// Wall time in milliseconds (what a caller waits for, threads included), with min and max over the
// repetitions next to the mean and median that --benchmark_repetitions reports.
void timed(benchmark::internal::Benchmark* b);

// For benchmarks that run a whole program once per repetition (seconds each): one iteration, a few
// repetitions, and the same min / max statistics.
void once_per_repetition(benchmark::internal::Benchmark* b, int repetitions);

// A fresh folder under the system temp folder, removed with the object.
class ScratchDir {
  public:
    explicit ScratchDir(const std::string& name);
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

// Writes the room of about n points as a binary PLY with colours and instance ids (what `seeground
// render` and the inspector load); returns the file size in bytes (the scene's raw size).
size_t write_room_ply(const std::filesystem::path& path, size_t n);

} // namespace sg::bench
