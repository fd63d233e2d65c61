#pragma once
// Runs a program the way a user does, for the benchmarks that time a whole command (evaluation, the
// inspector) or read its peak memory: fork + exec, wall time, and the child's own getrusage.
#include <string>
#include <vector>

namespace sg::bench {

struct ChildResult {
    int exit_code = -1; // 128 + signal when killed
    double wall_s = 0.0;
    double peak_rss_mb = 0.0; // ru_maxrss of the child (MiB)
    std::string output;       // stdout and stderr together
};

// argv[0] is looked up on PATH when it has no '/'. Output goes through a pipe, so a chatty command
// neither blocks nor clutters the benchmark's own output.
ChildResult run_child(const std::vector<std::string>& argv);

// The last non-empty line of a command's output, for a skip message.
std::string last_line(const std::string& output);

} // namespace sg::bench
