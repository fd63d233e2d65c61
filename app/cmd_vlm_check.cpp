// seeground vlm-check: one prompted image of a shipped scene to a server, for wiring up an endpoint.
#include "agent_args.h"
#include "commands.h"
#include "options.h"
#include "render/renderer.h"
#include "run_output.h"
#include "scene/io.h"
#include "util/json_file.h"
#include "util/terminal_text.h"

#include <cstdio>
#include <cstdlib>

namespace sg::app {

namespace {
std::filesystem::path first_shipped_scene() {
    const char* env = std::getenv("SG_DATA_DIR");
    const std::filesystem::path scenes = std::filesystem::path(env ? env : SG_DATA_DIR) / "scenes";
    const auto index = read_json_file(scenes / "index.json");
    return scenes /
           require_string(require_field(index, "scenes", "index.json").at(0), "path", "index.json.scenes[0]");
}
} // namespace

int cmd_vlm_check(const Argv& argv) {
    std::set<std::string> flags = kFlagNames;
    const Args a(argv, flags);
    if (a.flag("help")) {
        std::printf(
            "usage: seeground vlm-check --vlm-url URL --model NAME [--scene DIR] [--query TEXT] [--out "
            "DIR]\n\n"
            "Sends one prompted image of a shipped scene (parse, then choose) and prints the answer, the\n"
            "latency and the token counts of each exchange. The cache is off unless --cache is given.\n\n%s",
            kAgentHelp.c_str());
        return 0;
    }
    a.allow_only(names({kAgentOptionNames, kRenderOptionNames}, {"scene", "query", "out"}));
    std::vector<std::string> forwarded = argv;
    if (!a.get("cache") && !a.flag("replay"))
        forwarded.push_back("--no-cache"); // a check must reach the server
    forwarded.push_back("--agent=vlm");
    const Args agent_args(forwarded, flags);
    const std::filesystem::path out = a.get_or("out", "out/vlm-check");
    const Scene scene = load_scene(a.get_or("scene", first_shipped_scene().string()));
    const QueryText query{"vlm-check", scene.name, a.get_or("query", "the chair closest to the door")};
    auto agent = make_agent_from_args(agent_args, out);
    auto renderer = make_renderer();
    const GroundingTrace t = ground(scene, query, *agent, grounding_options(a), renderer.get());
    write_trace_artifacts(t, out);
    for (const auto& e : t.exchanges) {
        const auto tokens = e.meta.value("tokens", nlohmann::json::object());
        std::printf(
            "%-7s %7.0f ms  attempts %d  tokens in %s out %s  %s\n", e.stage.c_str(), e.latency_ms,
            e.attempts, tokens.value("prompt", nlohmann::json("?")).dump().c_str(),
            tokens.value("completion", nlohmann::json("?")).dump().c_str(),
            printable(e.response.substr(0, 160)).c_str()); // a server's text, escaped for the terminal
    }
    std::printf("answer: %s\nimage sent: %s\n", describe_answer(t, scene).c_str(),
                (out / "prompted.png").c_str());
    return t.predicted_id ? 0 : 1;
}

} // namespace sg::app
