#pragma once
// --agent and its settings (the VLM endpoint, model, cache) -> an Agent.
#include "agent/agent.h"
#include "args.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <set>

namespace sg::app {

extern const std::set<std::string> kAgentOptionNames;
extern const char* kAgentHelp;

// A maker of agents for the evaluation's workers (one each), sharing one request pool of in_flight
// requests for VLM agents; config describes the agent for config.json (no key).
struct AgentFactory {
    std::string name;
    std::function<std::unique_ptr<Agent>()> make;
    nlohmann::json config = nlohmann::json::object();
    // Query workers beyond the requests in flight. A VLM query renders and encodes its image between
    // two dependent calls; with only as many workers as request slots, a slot idles during each render.
    int extra_workers = 0;
};
AgentFactory make_agent_factory(const Args& args, const std::filesystem::path& out_dir, int in_flight);

// out_dir: where a VLM agent keeps its transcript (and copies of the prompt templates) for this run.
std::unique_ptr<Agent> make_agent_from_args(const Args& args, const std::filesystem::path& out_dir);

} // namespace sg::app
