#include "eval_command.h"

#include <fstream>

namespace sg::bench {

EvalRun run_eval(const std::filesystem::path& queries, const std::filesystem::path& olt,
                 const std::vector<std::string>& new_options, const std::vector<std::string>& common,
                 bool fallback_ok) {
    std::vector<std::string> argv = {SG_SEEGROUND_EXE, "eval",  "--queries",
                                     queries.string(), "--olt", olt.string()};
    std::vector<std::string> with_new = argv;
    with_new.insert(with_new.end(), new_options.begin(), new_options.end());
    with_new.insert(with_new.end(), common.begin(), common.end());
    EvalRun run{run_child(with_new), true};
    if (run.result.exit_code == 0 || !fallback_ok ||
        run.result.output.find("unknown option") == std::string::npos)
        return run;
    argv.insert(argv.end(), common.begin(), common.end());
    return {run_child(argv), false};
}

size_t count_lines(const std::filesystem::path& file) {
    std::ifstream in(file);
    size_t n = 0;
    for (std::string line; std::getline(in, line);)
        n += !line.empty();
    return n;
}

} // namespace sg::bench
