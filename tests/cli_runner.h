#pragma once
// Runs the real `seeground` executable, as users and their CI do, capturing exit code and output.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace sg::test {

struct CliResult {
    int exit_code = -1;
    std::string output; // stdout and stderr together
};

// env: "NAME=value ..." assignments placed before the command.
inline CliResult run_cli_env(const std::string& env, const std::string& arguments) {
    const std::string cmd = env + " " + std::string(SG_SEEGROUND_EXE) + " " + arguments + " 2>&1";
    CliResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    size_t n = 0;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
        r.output.append(buf.data(), n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CliResult run_cli(const std::string& arguments) {
    return run_cli_env("", arguments);
}

} // namespace sg::test
