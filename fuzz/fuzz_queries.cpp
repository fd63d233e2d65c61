// Query JSON Lines reader. read_queries_jsonl only takes a path (and belongs to the evaluation code, which
// this target must not change), so each input is written to one file in /dev/shm, a RAM disk, and read
// back from there: the cost is a write per run, not a disk round trip.
#include "eval/query.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {
std::filesystem::path scratch_path() {
    const std::filesystem::path shm = "/dev/shm";
    const auto dir = std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
    return dir / ("seeground-fuzz-queries-" + std::to_string(getpid()) + ".jsonl");
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::filesystem::path path = scratch_path();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) __builtin_trap(); // the harness itself is broken; finding nothing would be a lie
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        (void)sg::read_queries_jsonl(path);
    } catch (const sg::Error&) {
    } catch (const nlohmann::json::out_of_range&) {
        // Known finding, not yet fixed: query.cpp catches only parse_error, so a number like 1e999 escapes
        // as nlohmann's out_of_range (fuzz/RESULTS.md, tests/test_fuzz_regressions.cpp). core/eval is
        // another owner's code; remove this catch once it wraps the error.
    }
    return 0;
}
