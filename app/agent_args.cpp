#include "agent_args.h"

#include "util/error.h"

namespace sg::app {

const std::set<std::string> kAgentOptionNames = {"agent"};
const char* kAgentHelp = "agents:\n  --agent NAME          offline (default) | vlm\n";

// Interim: the agents land from their own branches next; until then every name is refused clearly.
std::unique_ptr<Agent> make_agent_from_args(const Args& args, const std::filesystem::path&) {
    throw Error("--agent",
                "agent '" + args.get_or("agent", "offline") + "' is not built into this binary yet");
}

} // namespace sg::app
