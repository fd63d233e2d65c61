#pragma once
// `seeground eval` as the benchmarks run it: the interface of the eval rewrite (--agent, --jobs,
// --out DIR), falling back to the older one (no --agent / --jobs, --out FILE) while a binary without
// it is being measured, so the offline numbers exist either way.
#include "child_process.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sg::bench {

struct EvalRun {
    ChildResult result;
    bool new_interface = true; // false: the binary did not take --agent / --jobs
};

// `extra` goes after --queries / --olt (agent options, --render...). fallback_ok: an offline run may
// retry without the new options; a VLM run cannot (the old eval has no VLM agent).
EvalRun run_eval(const std::filesystem::path& queries, const std::filesystem::path& olt,
                 const std::vector<std::string>& new_options, const std::vector<std::string>& common,
                 bool fallback_ok);

size_t count_lines(const std::filesystem::path& file);

} // namespace sg::bench
