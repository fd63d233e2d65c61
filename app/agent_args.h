#pragma once
// --agent and its settings (the VLM endpoint, model, cache) -> an Agent.
#include "agent/agent.h"
#include "args.h"

#include <filesystem>
#include <memory>
#include <set>

namespace sg::app {

extern const std::set<std::string> kAgentOptionNames;
extern const char* kAgentHelp;

// out_dir: where a VLM agent keeps its transcript (and copies of the prompt templates) for this run.
std::unique_ptr<Agent> make_agent_from_args(const Args& args, const std::filesystem::path& out_dir);

} // namespace sg::app
