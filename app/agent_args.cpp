#include "agent_args.h"

#include "agent/offline_agent.h"
#include "agent/vlm_agent.h"
#include "util/error.h"
#include "util/json_file.h"

#include <algorithm>
#include <cstdlib>

namespace sg::app {

const std::set<std::string> kAgentOptionNames = {
    "agent",          "vlm-url",        "model",    "api-key-env",
    "temperature",    "max-tokens",     "seed",     "timeout",
    "retries",        "cache",          "no-cache", "replay",
    "image-format",   "image-max-side", "prompts",  "corrective-turns",
    "max-response-mb"};

const char* kAgentHelp = R"(agents:
  --agent NAME          offline (default: no network, no model) | vlm (any OpenAI-compatible server)
  --vlm-url URL         base URL (default http://127.0.0.1:8000/v1: vLLM; Ollama http://127.0.0.1:11434/v1)
  --model NAME          model name as the server knows it (required for vlm)
  --api-key-env VAR     environment variable holding the key (default SEEGROUND_API_KEY, then OPENAI_API_KEY)
  --temperature T --max-tokens N --seed N
  --timeout S           per-request timeout in seconds (default 120); --retries N attempts (default 4)
  --max-response-mb N   a larger answer is an error, not a memory hog (default 16)
  --cache DIR           response cache (default ~/.cache/seeground/vlm); --no-cache; --replay (cache only)
  --image-format F      png (default) | jpeg;  --image-max-side N  downscale the image sent
  --prompts DIR         folder with parse.txt and choose.txt (default data/prompts)
  --corrective-turns N  follow-ups after an id that is not on the image (default 1)
)";

namespace {
std::filesystem::path default_cache_dir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return std::filesystem::path(x) / "seeground" / "vlm";
    if (const char* h = std::getenv("HOME"); h && *h)
        return std::filesystem::path(h) / ".cache" / "seeground" / "vlm";
    return ".cache/seeground/vlm";
}

VlmAgentConfig vlm_config_from_args(const Args& a, const std::filesystem::path& out_dir) {
    VlmAgentConfig c;
    c.chat.base_url = a.get_or("vlm-url", c.chat.base_url);
    c.chat.model = a.get_or("model", "");
    if (c.chat.model.empty())
        throw Error("--model", "the vlm agent needs a model name (e.g. --model Qwen2-VL-72B-Instruct)");
    if (auto env = a.get("api-key-env")) c.chat.api_key_env = *env;
    c.chat.temperature = a.number_or("temperature", c.chat.temperature);
    c.chat.max_tokens = a.int_or("max-tokens", c.chat.max_tokens);
    if (a.get("seed")) c.chat.seed = a.int_or("seed", 0);
    c.chat.request_timeout_ms =
        long(1000.0 * a.number_or("timeout", double(c.chat.request_timeout_ms) / 1000.0));
    c.chat.max_attempts = a.int_or("retries", c.chat.max_attempts);
    const double max_mb = a.number_or("max-response-mb", double(c.chat.max_response_bytes >> 20));
    if (!(max_mb > 0.0 && max_mb <= 4096.0))
        throw Error("--max-response-mb", "expected a size in MB between 0 and 4096");
    c.chat.max_response_bytes = size_t(max_mb * 1024.0 * 1024.0);
    const std::string format = a.get_or("image-format", "png");
    if (format != "png" && format != "jpeg")
        throw Error("--image-format", "expected png or jpeg, got '" + format + "'");
    c.image.format = format == "png" ? ImageFormat::Png : ImageFormat::Jpeg;
    c.image.max_side = a.int_or("image-max-side", 0);
    if (auto p = a.get("prompts")) c.prompts_dir = *p;
    c.corrective_turns = a.int_or("corrective-turns", c.corrective_turns);
    c.cache_mode = a.flag("no-cache") ? CacheMode::Off
                   : a.flag("replay") ? CacheMode::Replay
                                      : CacheMode::Normal;
    if (c.cache_mode != CacheMode::Off) c.cache_dir = a.get_or("cache", default_cache_dir().string());
    c.transcript_path = out_dir / "transcript.jsonl";
    return c;
}

// The exact templates used travel with the run's output, so a result can be traced to its prompt.
void copy_templates(const VlmAgentConfig& c, const std::filesystem::path& out_dir) {
    const auto used = c.prompts_dir.empty() ? default_data_dir() / "prompts" : c.prompts_dir;
    std::filesystem::create_directories(out_dir / "prompts");
    for (const char* f : {"parse.txt", "choose.txt"})
        std::filesystem::copy_file(used / f, out_dir / "prompts" / f,
                                   std::filesystem::copy_options::overwrite_existing);
}

std::unique_ptr<Agent> make_vlm_agent(const Args& a, const std::filesystem::path& out_dir) {
    const VlmAgentConfig c = vlm_config_from_args(a, out_dir);
    auto agent = std::make_unique<VlmAgent>(c); // loads and checks the templates
    copy_templates(c, out_dir);
    return agent;
}

// What changes a VLM run's answers (never the key): recorded in config.json, compared on resume.
nlohmann::json vlm_config_json(const VlmAgentConfig& c) {
    nlohmann::json j = {{"base_url", c.chat.base_url},
                        {"model", c.chat.model},
                        {"temperature", c.chat.temperature},
                        {"max_tokens", c.chat.max_tokens},
                        {"image_format", c.image.format == ImageFormat::Png ? "png" : "jpeg"},
                        {"image_max_side", c.image.max_side},
                        {"prompts", c.prompts_dir.empty() ? "data/prompts" : c.prompts_dir.string()},
                        {"corrective_turns", c.corrective_turns}};
    j["seed"] = c.chat.seed ? nlohmann::json(*c.chat.seed) : nlohmann::json();
    return j;
}
} // namespace

AgentFactory make_agent_factory(const Args& a, const std::filesystem::path& out_dir, int in_flight) {
    const std::string name = a.get_or("agent", "offline");
    AgentFactory f;
    if (name == "offline") {
        ScoringParams params;
        if (const auto file = a.get("agent-options")) {
            params = ScoringParams::from_json(read_json_file(*file));
            f.config["agent_options"] = read_json_file(*file);
        }
        f.name = OfflineAgent(params).name();
        f.make = [params] { return std::make_unique<OfflineAgent>(params); };
    } else if (name == "vlm") {
        const VlmAgentConfig c = vlm_config_from_args(a, out_dir);
        VlmAgent check(c); // fails now, before any worker starts, when a template is broken
        copy_templates(c, out_dir);
        auto pool = std::make_shared<RequestPool>(size_t(std::max(1, in_flight)));
        if (const int limit = a.int_or("endpoint-limit", 0); limit > 0)
            pool->set_endpoint_limit(c.chat.base_url, size_t(limit));
        f.name = check.name();
        f.config["vlm"] = vlm_config_json(c);
        auto client = std::make_shared<ChatClient>(c.chat);
        f.make = [c, pool, client] { return std::make_unique<VlmAgent>(c, pool, client); };
        f.workers_per_request = 2;
    } else {
        throw Error("--agent", "unknown agent '" + name + "' (expected offline or vlm)");
    }
    f.config["agent"] = f.name;
    return f;
}

std::unique_ptr<Agent> make_agent_from_args(const Args& a, const std::filesystem::path& out_dir) {
    const std::string name = a.get_or("agent", "offline");
    if (name == "offline") return std::make_unique<OfflineAgent>();
    if (name == "vlm") return make_vlm_agent(a, out_dir);
    throw Error("--agent", "unknown agent '" + name + "' (expected offline or vlm)");
}

} // namespace sg::app
