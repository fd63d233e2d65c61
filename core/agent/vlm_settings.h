#pragma once
// Every option of the VLM agent declared once, as grounding_settings.h declares the grounding settings:
// the command line's names, their --help lines with defaults, Python's VlmConfig keywords, how each sets
// VlmAgentConfig (checked, with the same messages for both) and how config.json records the ones that
// change answers all come from this table, so a new option is one row.
#include "agent/vlm_agent.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace sg {

// The values given for one option, in the order given; none: absent; a switch given: one empty value.
using GivenValues = std::vector<std::string>;

struct VlmSetting {
    std::string option;       // the command line's name, without "--": "timeout"
    std::string keyword;      // Python's VlmConfig keyword and property, and config.json's key: "timeout_s"
    std::string value;        // its placeholder in --help ("N"); empty for a switch
    std::string help;         // what it does; --help adds "(default X)"
    std::string default_text; // that X; empty: none shown
    // Sets the config from what was given, checked; throws sg::Error naming `where` ("--timeout" or
    // "timeout_s"). Called for absent options too, so a required option (--model) or a default that
    // follows another option (--max-tokens-retry) is handled in its own row.
    std::function<void(VlmAgentConfig&, const GivenValues&, const std::string& where)> apply;
    // The value the config holds: Python's property and, when recorded, config.json's.
    std::function<nlohmann::json(const VlmAgentConfig&)> get;
    // config.json records it: it changes answers (where and how requests are sent, the key and the
    // cache do not).
    bool recorded = false;
    // Recorded, but it says where answers came from, not what was asked (the server's URL): a resume or
    // a merge does not compare it.
    bool deployment = false;
    [[nodiscard]] bool is_switch() const { return value.empty(); }
};

// In --help's order, which is also the order the rows apply in: --no-cache wins over --replay.
std::span<const VlmSetting> vlm_settings();

// Which name an error gives: the command line's "--option" or Python's keyword.
enum class NamedBy { Option, Keyword };

// Every row applied to config; given(row) says what the command line (or Python's keywords) hold for
// it. Apply the profile first: the options override its choices.
void apply_vlm_settings(VlmAgentConfig& config, const std::function<GivenValues(const VlmSetting&)>& given,
                        NamedBy named = NamedBy::Option);

// What changes a VLM run's answers (never the key): config.json's "vlm", which --resume compares.
nlohmann::json vlm_config_json(const VlmAgentConfig& config);

// A key of config.json's "vlm" that --resume and merge leave out of the comparison (deployment rows).
bool vlm_deployment_field(const std::string& keyword);

} // namespace sg
