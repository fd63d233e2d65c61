// Rendering and loading benchmarks (issue [perf] sets the targets; no timing lives in the tests).
// 1000 x 1000 colour + depth, 3-pixel splats, scenes of N random points on the surfaces of a room.
#include "render/renderer.h"
#include "scene/io.h"
#include "scene/procedural.h"
#include "view/strategy.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace sg;

namespace {
Scene room_with_points(size_t n) {
    // The procedural room at a density that gives about n points.
    ProceduralRoomOptions probe;
    probe.points_per_m2 = 1000.0f;
    probe.with_mesh = false;
    const size_t at_1000 = make_procedural_room(probe).points.size();
    ProceduralRoomOptions o = probe;
    o.points_per_m2 = 1000.0f * float(n) / float(at_1000);
    return make_procedural_room(o);
}

Camera bench_camera(const Scene& s) {
    return query_aligned_camera(s.bounds(), s.bounds().center, s.find(1)->box.center, ViewOptions{});
}

void BM_RenderPoints(benchmark::State& state) {
    const Scene s = room_with_points(size_t(state.range(0)));
    auto r = make_renderer();
    const Camera cam = bench_camera(s);
    RenderOptions o;
    o.mode = RenderMode::Points;
    r->render(s, cam, o); // upload once, as an evaluation over one scene does
    for (auto _ : state) benchmark::DoNotOptimize(r->render(s, cam, o));
    state.counters["points"] = double(s.points.size());
}
BENCHMARK(BM_RenderPoints)->Arg(40000)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadPly200k(benchmark::State& state) {
    const Scene s = room_with_points(200000);
    const auto path = std::filesystem::temp_directory_path() / "sg_bench_200k.ply";
    PlyContent c;
    c.positions = s.points.positions;
    c.colors = s.points.colors;
    write_ply(path, c);
    for (auto _ : state) benchmark::DoNotOptimize(read_ply(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_LoadPly200k)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

BENCHMARK_MAIN();
