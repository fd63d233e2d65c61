// Marker placement for crowded views (issue [hardening-2]: <= 0.3 s per query at 10,000 objects; the
// first placement checked each marker against every other and took 27.5 s): place_markers plus the
// per-query checks the prompt ceiling makes of the result (legible_markers, overlapping_markers), on
// the visible centres of n objects scattered over a 1000 x 1000 view, as a detector's many small boxes
// of a whole scan look from a distance. Small and large visible parts are mixed, so some markers stay
// on their objects and others are nudged the whole search radius.
#include "bench_common.h"

#include "prompt/markers.h"

#include <algorithm>
#include <random>

namespace sg::bench {
namespace {

std::vector<ObjectVisibility> scattered_objects(size_t n) {
    std::mt19937 rng(20261224);
    std::uniform_real_distribution<float> where(0.0f, 1000.0f);
    std::uniform_int_distribution<int> pixels(20, 4000);
    std::vector<ObjectVisibility> out(n);
    for (size_t i = 0; i < n; ++i) {
        out[i].id = int(i);
        out[i].centre = {where(rng), where(rng)};
        out[i].visible_pixels = out[i].projected_pixels = pixels(rng);
    }
    return out;
}

void BM_Markers(benchmark::State& state, size_t n) {
    const auto objects = scattered_objects(n);
    size_t overlapping = 0, legible = 0;
    for (auto _ : state) {
        const auto markers = place_markers(objects, 1000, 1000, 1);
        const auto readable = legible_markers(markers, 1000, 1000);
        overlapping = size_t(overlapping_markers(markers));
        legible = size_t(std::count(readable.begin(), readable.end(), true));
        benchmark::DoNotOptimize(markers.data());
    }
    state.counters["objects"] = double(n);
    state.counters["legible"] = double(legible);
    state.counters["overlapping"] = double(overlapping);
}

[[maybe_unused]] const bool registered = [] {
    for (size_t n : {1000, 5000, 10000})
        timed(benchmark::RegisterBenchmark(("markers/" + std::to_string(n)).c_str(), BM_Markers, n));
    return true;
}();

} // namespace
} // namespace sg::bench
