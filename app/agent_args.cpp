#include "agent_args.h"

#include "agent/offline_agent.h"
#include "agent/vlm_agent.h"
#include "util/checked_number.h"
#include "util/error.h"
#include "util/json_file.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace sg::app {

namespace {
std::string whole(double v) {
    return number_text(v);
}

OptionSection make_agent_section() {
    const ChatConfig chat;
    const VlmAgentConfig vlm;
    return {
        "agents",
        {{"agent", "NAME", "offline (no network, no model) | vlm (any OpenAI-compatible server)", "offline"},
         {"vlm-url", "URL",
          "API base, http or https (vLLM: http://127.0.0.1:8000/v1; Ollama: http://127.0.0.1:11434/v1). "
          "Give it several times for replicas of one model: each request goes to the least busy one, one "
          "that refuses connections is rested and retried later",
          chat.base_url},
         {"endpoint-limit", "N", "at most N requests in flight to each endpoint (0: no limit)",
          std::to_string(chat.endpoint_limit)},
         {"model", "NAME", "model name as the server knows it (required for vlm)", ""},
         {"api-key-env", "VAR",
          "environment variable holding the key (OPENAI_API_KEY is used for https URLs only, or when "
          "named here)",
          chat.api_key_env},
         {"allow-insecure-key", "",
          "send the key over plain http to a host other than this machine "
          "(refused otherwise)",
          ""},
         {"temperature", "T",
          "sampling temperature (release profile: left out); `none` leaves it out (models that accept only "
          "their own)",
          whole(*chat.temperature)},
         {"max-tokens", "N", "answer budget (release profile: 0); 0 leaves it out (the server decides)",
          std::to_string(chat.max_tokens)},
         {"max-tokens-retry", "N",
          "an answer cut off by the budget (finish_reason \"length\", e.g. a reasoning model still "
          "thinking) is asked again once with N tokens (0: no retry); cut off again, the query is an "
          "error, never a guess",
          "4 x --max-tokens"},
         {"extra-body", "JSON",
          "an object merged into every request body, or @FILE holding one, e.g. '{\"top_p\": 0.9}' or "
          "vLLM's '{\"chat_template_kwargs\": {\"enable_thinking\": false}}'; recorded in config.json",
          ""},
         {"seed", "N", "sampling seed sent with each request", ""},
         {"timeout", "S", "per-request timeout in seconds", whole(double(chat.request_timeout_ms) / 1000.0)},
         {"retries", "N", "attempts per request", std::to_string(chat.max_attempts)},
         {"max-response-mb", "N", "a larger answer is an error, not a memory hog",
          std::to_string(chat.max_response_bytes >> 20)},
         {"cache", "DIR", "response cache", default_cache_dir().string()},
         {"no-cache", "", "no response cache", ""},
         {"replay", "", "answer from the cache only (a miss is an error)", ""},
         {"image-format", "F", "png | jpeg", "png"},
         {"image-max-side", "N",
          "downscale the image sent to this many pixels on its longer side (0: as rendered)",
          std::to_string(vlm.image.max_side)},
         {"prompts", "DIR", "folder with parse.txt and choose.txt", "data/prompts"},
         {"corrective-turns", "N",
          "follow-ups after an id that is not on the image (release profile: 0, and any id is taken)",
          std::to_string(vlm.corrective_turns)}}};
}
} // namespace

const OptionSection& agent_section() {
    static const OptionSection section = make_agent_section();
    return section;
}

const std::set<std::string> kAgentOptionNames = agent_section().names();
const std::string kAgentHelp = agent_section().help();

namespace {

nlohmann::json extra_body(const std::string& value) {
    const bool from_file = !value.empty() && value[0] == '@';
    const std::string where = from_file ? "--extra-body " + value : std::string("--extra-body");
    nlohmann::json j;
    if (from_file) {
        j = read_json_file(value.substr(1));
    } else {
        j = nlohmann::json::parse(value, nullptr, false);
        if (j.is_discarded())
            throw Error(where, "not valid JSON (quote it for the shell: '{\"top_p\": 0.9}')");
    }
    if (!j.is_object()) throw Error(where, "expected a JSON object, e.g. {\"top_p\": 0.9}");
    return j;
}

// What config.json may show of --extra-body: a field named like a credential is not written out.
nlohmann::json without_secrets(const nlohmann::json& j) {
    if (!j.is_object()) return j;
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : j.items()) {
        std::string low = k;
        for (char& ch : low)
            ch = char(std::tolower(static_cast<unsigned char>(ch)));
        const bool secret = low.find("key") != std::string::npos || low.find("secret") != std::string::npos ||
                            low.find("password") != std::string::npos ||
                            low.find("auth") != std::string::npos ||
                            (low.size() >= 5 && low.compare(low.size() - 5, 5, "token") == 0);
        out[k] = secret ? nlohmann::json("[redacted]") : without_secrets(v);
    }
    return out;
}

VlmAgentConfig vlm_config_from_args(const Args& a, const std::filesystem::path& out_dir,
                                    const ProfileChoice& profile, const std::atomic<bool>* cancel = nullptr) {
    VlmAgentConfig c;
    apply_profile(*profile.profile, profile.release, c); // the options below override its choices
    const auto urls = a.get_all("vlm-url");
    if (!urls.empty()) c.chat.base_url = urls.front();
    c.chat.replica_urls.assign(urls.size() > 1 ? urls.begin() + 1 : urls.end(), urls.end());
    c.chat.model = a.get_or("model", "");
    if (c.chat.model.empty())
        throw Error("--model", "the vlm agent needs a model name (e.g. --model Qwen2-VL-72B-Instruct)");
    if (auto env = a.get("api-key-env")) c.chat.api_key_env = *env;
    c.chat.allow_insecure_key = a.flag("allow-insecure-key");
    if (a.get("temperature") == std::optional<std::string>("none"))
        c.chat.temperature.reset();
    else if (a.get("temperature"))
        c.chat.temperature = a.number_or("temperature", 0.0);
    c.chat.max_tokens = a.int_or("max-tokens", c.chat.max_tokens);
    if (c.chat.max_tokens < 0) throw Error("--max-tokens", "expected 0 (leave it out) or a positive count");
    c.retry_max_tokens = a.int_or("max-tokens-retry", 4 * c.chat.max_tokens);
    if (c.retry_max_tokens < 0)
        throw Error("--max-tokens-retry", "expected 0 (no retry) or a positive count");
    if (auto extra = a.get("extra-body")) c.chat.extra_params = extra_body(*extra);
    const int limit = a.int_or("endpoint-limit", 0);
    if (limit < 0) throw Error("--endpoint-limit", "expected 0 (no limit) or a positive count");
    c.chat.endpoint_limit = size_t(limit);
    c.chat.cancel = cancel;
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
// Texts read from the release's clone are named in config.json instead (the project copies none of them).
void copy_templates(const VlmAgentConfig& c, const std::filesystem::path& out_dir) {
    if (c.parse_template || c.choose_template) return;
    const auto used = c.prompts_dir.empty() ? default_data_dir() / "prompts" : c.prompts_dir;
    std::filesystem::create_directories(out_dir / "prompts");
    for (const char* f : {"parse.txt", "choose.txt"})
        std::filesystem::copy_file(used / f, out_dir / "prompts" / f,
                                   std::filesystem::copy_options::overwrite_existing);
}

std::unique_ptr<Agent> make_vlm_agent(const Args& a, const std::filesystem::path& out_dir,
                                      const ProfileChoice& profile) {
    const VlmAgentConfig c = vlm_config_from_args(a, out_dir, profile);
    auto agent = std::make_unique<VlmAgent>(c); // loads and checks the templates
    copy_templates(c, out_dir);
    return agent;
}

// What changes a VLM run's answers (never the key): recorded in config.json, compared on resume.
nlohmann::json vlm_config_json(const VlmAgentConfig& c) {
    nlohmann::json j = {
        {"base_url", c.chat.base_url},
        {"model", c.chat.model},
        {"temperature", c.chat.temperature ? nlohmann::json(*c.chat.temperature) : nlohmann::json()},
        {"max_tokens", c.chat.max_tokens},
        {"max_tokens_retry", c.retry_max_tokens},
        {"extra_body", without_secrets(c.chat.extra_params)},
        {"image_format", c.image.format == ImageFormat::Png ? "png" : "jpeg"},
        {"image_max_side", c.image.max_side},
        {"prompts", c.choose_template       ? c.choose_template->origin()
                    : c.prompts_dir.empty() ? "data/prompts"
                                            : c.prompts_dir.string()},
        {"answer_rule", c.answer_rule == AnswerRule::ReleaseAnyId ? "release: any id" : "marked ids"},
        {"corrective_turns", c.corrective_turns}};
    j["seed"] = c.chat.seed ? nlohmann::json(*c.chat.seed) : nlohmann::json();
    return j;
}
} // namespace

AgentFactory make_agent_factory(const Args& a, const std::filesystem::path& out_dir, int in_flight,
                                const std::atomic<bool>* cancel, const ProfileChoice* profile) {
    const ProfileChoice choice = profile ? *profile : profile_from_args(a);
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
        const VlmAgentConfig c = vlm_config_from_args(a, out_dir, choice, cancel);
        // Both fail now, before any worker starts: a bad URL, a key that must not go out, a broken
        // template. The client's endpoints hold the per-endpoint limits; the pool the overall one.
        auto client = std::make_shared<ChatClient>(c.chat);
        VlmAgent check(c, nullptr, client);
        copy_templates(c, out_dir);
        auto pool = std::make_shared<RequestPool>(size_t(std::max(1, in_flight)));
        f.name = check.name();
        f.config["vlm"] = vlm_config_json(c);
        f.make = [c, pool, client] { return std::make_unique<VlmAgent>(c, pool, client); };
        f.workers_per_request = 2;
    } else {
        throw Error("--agent", "unknown agent '" + name + "' (expected offline or vlm)");
    }
    f.config["agent"] = f.name;
    f.config["profile"] = choice.profile->name;
    if (choice.release)
        f.config["release_dir"] = std::filesystem::absolute(choice.release->dir).lexically_normal().string();
    return f;
}

std::unique_ptr<Agent> make_agent_from_args(const Args& a, const std::filesystem::path& out_dir,
                                            const ProfileChoice* profile) {
    const std::string name = a.get_or("agent", "offline");
    if (name == "offline") return std::make_unique<OfflineAgent>();
    if (name == "vlm") return make_vlm_agent(a, out_dir, profile ? *profile : profile_from_args(a));
    throw Error("--agent", "unknown agent '" + name + "' (expected offline or vlm)");
}

} // namespace sg::app
