#include "agent/vlm_settings.h"

#include "util/checked_number.h"
#include "util/error.h"
#include "util/json_file.h"
#include "vlm/credentials.h"
#include "vlm/response_cache.h"

#include <cmath>

namespace sg {

namespace {

using C = VlmAgentConfig;
using json = nlohmann::json;
// The rows' lambdas capture nothing, so plain function pointers hold them.
using SetFromText = void (*)(C&, const std::string& text, const std::string& where);
using SetFromAll = void (*)(C&, const GivenValues& given, const std::string& where);
using Get = json (*)(const C&);

VlmSetting head(std::string option, std::string keyword, std::string value, std::string help,
                std::string default_text, Get get) {
    VlmSetting s;
    s.option = std::move(option);
    s.keyword = std::move(keyword);
    s.value = std::move(value);
    s.help = std::move(help);
    s.default_text = std::move(default_text);
    s.get = get;
    return s;
}

// An option that, given, sets the config from its last value; absent, leaves the config (the defaults or
// the profile's choice) as it is.
VlmSetting given(std::string option, std::string keyword, std::string value, std::string help,
                 std::string default_text, SetFromText set, Get get) {
    VlmSetting s = head(std::move(option), std::move(keyword), std::move(value), std::move(help),
                        std::move(default_text), get);
    s.apply = [set](C& c, const GivenValues& v, const std::string& where) {
        if (!v.empty()) set(c, v.back(), where);
    };
    return s;
}

// An option whose row also decides what its absence means.
VlmSetting always(std::string option, std::string keyword, std::string value, std::string help,
                  std::string default_text, SetFromAll set, Get get) {
    VlmSetting s = head(std::move(option), std::move(keyword), std::move(value), std::move(help),
                        std::move(default_text), get);
    s.apply = set;
    return s;
}

// An option that changes answers: config.json records it under its keyword.
VlmSetting recorded(VlmSetting s) {
    s.recorded = true;
    return s;
}

// Recorded in config.json for the record, never compared: where the answers came from.
VlmSetting deployment(VlmSetting s) {
    s.recorded = true;
    s.deployment = true;
    return s;
}

// The sane range of each number option, declared once: -1 retries or 1e308 degrees of temperature
// were taken without a word. Budgets stay far below int's range so 4 x --max-tokens cannot overflow.
constexpr NumberRange kEndpointLimit{0, 100000, "requests (0: no limit)"};
constexpr NumberRange kTemperature{0, 10, ""};
constexpr NumberRange kMaxTokens{0, 10000000, "tokens (0: the server decides)"};
constexpr NumberRange kMaxTokensRetry{0, 40000000, "tokens (0: no retry)"};
constexpr NumberRange kSeed{0, 2147483647, ""};
constexpr NumberRange kRetries{1, 100, "attempts"};
constexpr NumberRange kImageMaxSide{0, 8192, "pixels (0: as rendered)"};
constexpr NumberRange kCorrectiveTurns{0, 10, "follow-ups"};

// As every whole-number option reads: "1e3" is 1000; "1.5", hex and values outside range are refused.
int whole(const std::string& text, const std::string& where, const NumberRange& range) {
    return parse_whole_number(text, range, where);
}

json extra_body(const std::string& value, const std::string& option) {
    const bool from_file = !value.empty() && value[0] == '@';
    const std::string where = from_file ? option + " " + value : option;
    json j;
    if (from_file) {
        j = read_json_file(value.substr(1));
    } else {
        j = try_parse_json(value);
        if (j.is_discarded())
            throw Error(where, "not valid JSON (quote it for the shell: '{\"top_p\": 0.9}')");
    }
    if (!j.is_object()) throw Error(where, "expected a JSON object, e.g. {\"top_p\": 0.9}");
    // Fields the program or an option sets: silently dropped (model, messages, stream) or silently
    // winning over the option (an extra max_tokens defeated the longer-answer retry, whose error then
    // named the option's budget).
    static const std::pair<const char*, const char*> kOwned[] = {{"model", "--model"},
                                                                 {"messages", "the prompt templates"},
                                                                 {"stream", "nothing (always false)"},
                                                                 {"max_tokens", "--max-tokens"},
                                                                 {"temperature", "--temperature"},
                                                                 {"seed", "--seed"}};
    for (const auto& [field, instead] : kOwned)
        if (j.contains(field))
            throw Error(where, std::string("'") + field + "' is set by the program; use " + instead);
    return j;
}

std::vector<VlmSetting> make_settings() {
    const ChatConfig chat;
    const VlmAgentConfig vlm;
    return {
        deployment(always(
            "vlm-url", "base_url", "URL",
            "API base, http or https (vLLM: http://127.0.0.1:8000/v1; Ollama: "
            "http://127.0.0.1:11434/v1). Give it several times for replicas of one model: each "
            "request goes to the least busy one, one that refuses connections or answers 5xx is "
            "rested and retried later",
            chat.base_url,
            [](C& c, const GivenValues& urls, const std::string&) {
                if (!urls.empty()) c.chat.base_url = urls.front();
                c.chat.replica_urls.assign(urls.size() > 1 ? urls.begin() + 1 : urls.end(), urls.end());
            },
            [](const C& c) { return json(c.chat.base_url); })),
        given(
            "endpoint-limit", "endpoint_limit", "N",
            "at most N requests in flight to each endpoint (0: no limit)",
            std::to_string(chat.endpoint_limit),
            [](C& c, const std::string& text, const std::string& where) {
                c.chat.endpoint_limit = size_t(whole(text, where, kEndpointLimit));
            },
            [](const C& c) { return json(c.chat.endpoint_limit); }),
        // Required: its absence is an error.
        recorded(always(
            "model", "model", "NAME", "model name as the server knows it (required for vlm)", "",
            [](C& c, const GivenValues& v, const std::string& where) {
                c.chat.model = v.empty() ? "" : v.back();
                if (c.chat.model.empty())
                    throw Error(where, "the vlm agent needs a model name (e.g. Qwen2-VL-72B-Instruct)");
            },
            [](const C& c) { return json(c.chat.model); })),
        given(
            "api-key-env", "api_key_env", "VAR",
            "environment variable holding the key (OPENAI_API_KEY is used for https URLs only, or when "
            "named here)",
            chat.api_key_env,
            [](C& c, const std::string& text, const std::string&) { c.chat.api_key_env = text; },
            [](const C& c) { return json(c.chat.api_key_env); }),
        given(
            "allow-insecure-key", "allow_insecure_key", "",
            "send the key over plain http to a host other than this machine (refused otherwise)", "",
            [](C& c, const std::string&, const std::string&) { c.chat.allow_insecure_key = true; },
            [](const C& c) { return json(c.chat.allow_insecure_key); }),
        recorded(given(
            "temperature", "temperature", "T",
            "sampling temperature (release profile: left out); `none` leaves it out (models that "
            "accept only their own)",
            number_text(*chat.temperature),
            [](C& c, const std::string& text, const std::string& where) {
                if (text == "none")
                    c.chat.temperature.reset();
                else
                    c.chat.temperature = check_range(parse_number(text, where), kTemperature, where);
            },
            [](const C& c) { return c.chat.temperature ? json(*c.chat.temperature) : json(); })),
        recorded(given(
            "max-tokens", "max_tokens", "N",
            "answer budget (release profile: 0); 0 leaves it out (the server decides)",
            std::to_string(chat.max_tokens),
            [](C& c, const std::string& text, const std::string& where) {
                c.chat.max_tokens = whole(text, where, kMaxTokens);
            },
            [](const C& c) { return json(c.chat.max_tokens); })),
        // Absent, it follows the budget: the profile's or --max-tokens's (the row above).
        recorded(always(
            "max-tokens-retry", "max_tokens_retry", "N",
            "an answer cut off by the budget (finish_reason \"length\", e.g. a reasoning model "
            "still thinking) is asked again once with N tokens (0: no retry); cut off again, the "
            "query is an error, never a guess",
            "4 x the answer budget",
            [](C& c, const GivenValues& v, const std::string& where) {
                c.retry_max_tokens =
                    v.empty() ? 4 * c.chat.max_tokens : whole(v.back(), where, kMaxTokensRetry);
            },
            [](const C& c) { return json(c.retry_max_tokens); })),
        recorded(given(
            "extra-body", "extra_body", "JSON",
            "an object merged into every request body, or @FILE holding one, e.g. '{\"top_p\": "
            "0.9}' or vLLM's '{\"chat_template_kwargs\": {\"enable_thinking\": false}}'; recorded "
            "in config.json",
            "",
            [](C& c, const std::string& text, const std::string& where) {
                c.chat.extra_params = extra_body(text, where);
            },
            [](const C& c) { return without_credentials(c.chat.extra_params); })),
        recorded(given(
            "seed", "seed", "N", "sampling seed sent with each request", "",
            [](C& c, const std::string& text, const std::string& where) {
                c.chat.seed = whole(text, where, kSeed);
            },
            [](const C& c) { return c.chat.seed ? json(*c.chat.seed) : json(); })),
        // A day at most: long(1000 * 1e300) is undefined, and 0 ms would mean no timeout to libcurl.
        given(
            "timeout", "timeout_s", "S", "per-request timeout in seconds",
            number_text(double(chat.request_timeout_ms) / 1000.0),
            [](C& c, const std::string& text, const std::string& where) {
                const double s = check_range(parse_number(text, where), {0.001, 86400.0, "seconds"}, where);
                c.chat.request_timeout_ms = std::lround(1000.0 * s);
            },
            [](const C& c) { return json(double(c.chat.request_timeout_ms) / 1000.0); }),
        given(
            "retries", "retries", "N", "attempts per request", std::to_string(chat.max_attempts),
            [](C& c, const std::string& text, const std::string& where) {
                c.chat.max_attempts = whole(text, where, kRetries);
            },
            [](const C& c) { return json(c.chat.max_attempts); }),
        given(
            "max-response-mb", "max_response_mb", "N", "a larger answer is an error, not a memory hog",
            std::to_string(chat.max_response_bytes >> 20),
            [](C& c, const std::string& text, const std::string& where) {
                const double mb = parse_number(text, where);
                if (!(mb > 0.0 && mb <= 4096.0))
                    throw Error(where, "expected a size in MB between 0 and 4096");
                c.chat.max_response_bytes = size_t(mb * 1024.0 * 1024.0);
            },
            [](const C& c) { return json(double(c.chat.max_response_bytes) / (1024.0 * 1024.0)); }),
        // Absent, the default folder; --no-cache (below) clears it.
        always(
            "cache", "cache", "DIR", "response cache", default_cache_dir().string(),
            [](C& c, const GivenValues& v, const std::string&) {
                c.cache_dir = v.empty() ? default_cache_dir() : std::filesystem::path(v.back());
            },
            [](const C& c) { return json(c.cache_dir.string()); }),
        given(
            "no-cache", "no_cache", "", "no response cache", "",
            [](C& c, const std::string&, const std::string&) {
                c.cache_mode = CacheMode::Off;
                c.cache_dir.clear();
            },
            [](const C& c) { return json(c.cache_mode == CacheMode::Off); }),
        // --no-cache wins, whichever comes first on the command line.
        given(
            "replay", "replay", "", "answer from the cache only (a miss is an error)", "",
            [](C& c, const std::string&, const std::string&) {
                if (c.cache_mode != CacheMode::Off) c.cache_mode = CacheMode::Replay;
            },
            [](const C& c) { return json(c.cache_mode == CacheMode::Replay); }),
        recorded(given(
            "image-format", "image_format", "F", "png | jpeg", "png",
            [](C& c, const std::string& text, const std::string& where) {
                if (text != "png" && text != "jpeg")
                    throw Error(where, "expected png or jpeg, got '" + text + "'");
                c.image.format = text == "png" ? ImageFormat::Png : ImageFormat::Jpeg;
            },
            [](const C& c) { return json(c.image.format == ImageFormat::Png ? "png" : "jpeg"); })),
        recorded(given(
            "image-max-side", "image_max_side", "N",
            "downscale the image sent to this many pixels on its longer side (0: as rendered)",
            std::to_string(vlm.image.max_side),
            [](C& c, const std::string& text, const std::string& where) {
                c.image.max_side = whole(text, where, kImageMaxSide);
            },
            [](const C& c) { return json(c.image.max_side); })),
        // The release profile's templates come from the user's clone: config.json names that file.
        recorded(given(
            "prompts", "prompts", "DIR", "folder with parse.txt and choose.txt", "data/prompts",
            [](C& c, const std::string& text, const std::string&) { c.prompts_dir = text; },
            [](const C& c) {
                return json(c.choose_template       ? c.choose_template->origin()
                            : c.prompts_dir.empty() ? "data/prompts"
                                                    : c.prompts_dir.string());
            })),
        recorded(given(
            "corrective-turns", "corrective_turns", "N",
            "follow-ups after an id that is not on the image (release profile: 0, and any id is "
            "taken)",
            std::to_string(vlm.corrective_turns),
            [](C& c, const std::string& text, const std::string& where) {
                c.corrective_turns = whole(text, where, kCorrectiveTurns);
            },
            [](const C& c) { return json(c.corrective_turns); })),
    };
}

} // namespace

std::span<const VlmSetting> vlm_settings() {
    static const std::vector<VlmSetting> table = make_settings();
    return table;
}

void apply_vlm_settings(VlmAgentConfig& config, const std::function<GivenValues(const VlmSetting&)>& given,
                        NamedBy named) {
    for (const VlmSetting& s : vlm_settings())
        s.apply(config, given(s), named == NamedBy::Option ? "--" + s.option : s.keyword);
}

nlohmann::json vlm_config_json(const VlmAgentConfig& c) {
    json j = json::object();
    for (const VlmSetting& s : vlm_settings())
        if (s.recorded) j[s.keyword] = s.get(c);
    // The profile's choice; no option sets it.
    j["answer_rule"] = c.answer_rule == AnswerRule::ReleaseAnyId ? "release: any id" : "marked ids";
    return j;
}

bool vlm_deployment_field(const std::string& keyword) {
    for (const VlmSetting& s : vlm_settings())
        if (s.keyword == keyword) return s.deployment;
    return false;
}

} // namespace sg
