#include "bench_common.h"

#include "scene/io.h"
#include "scene/procedural.h"

#include <unistd.h>

#include <algorithm>
#include <map>

namespace sg::bench {

const Scene& room_with_points(size_t n) {
    static std::map<size_t, Scene> rooms;
    auto it = rooms.find(n);
    if (it != rooms.end()) return it->second;
    // The density that gives about n points, from the count at a known density.
    ProceduralRoomOptions probe;
    probe.points_per_m2 = 1000.0f;
    probe.with_mesh = false;
    const size_t at_1000 = make_procedural_room(probe).points.size();
    ProceduralRoomOptions o = probe;
    o.points_per_m2 = 1000.0f * float(n) / float(at_1000);
    return rooms.emplace(n, make_procedural_room(o)).first->second;
}

namespace {
void min_max(benchmark::internal::Benchmark* b) {
    b->ComputeStatistics("min",
                         [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
    b->ComputeStatistics("max",
                         [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); });
}
} // namespace

void timed(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    min_max(b);
}

void once_per_repetition(benchmark::internal::Benchmark* b, int repetitions) {
    b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(repetitions);
    min_max(b);
}

ScratchDir::ScratchDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            ("sg-bench-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

size_t write_room_ply(const std::filesystem::path& path, size_t n) {
    const Scene& s = room_with_points(n);
    PlyContent c;
    c.positions = s.points.positions;
    c.colors = s.points.colors;
    c.instance_ids.assign(s.points.size(), -1); // -1: no object (walls, floor)
    for (const auto& o : s.objects)
        for (uint32_t i : o.point_indices)
            c.instance_ids[i] = o.id;
    write_ply(path, c);
    return size_t(std::filesystem::file_size(path));
}

} // namespace sg::bench
