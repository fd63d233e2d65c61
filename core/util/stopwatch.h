#pragma once
// Wall-clock time of a step, in milliseconds, for the logs and the trace.
#include <chrono>

namespace sg {

using Stopwatch = std::chrono::steady_clock;

inline double ms_since(Stopwatch::time_point t0) {
    return std::chrono::duration<double, std::milli>(Stopwatch::now() - t0).count();
}

} // namespace sg
