#pragma once
// Every option of the VLM agent declared once, as grounding_settings.h declares the grounding settings:
// the command line's names, their --help lines with defaults, how each sets VlmAgentConfig (checked) and
// how config.json records the ones that change answers all come from this table, so a new option is one
// row.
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
    std::string option;       // the command line's name, without "--": "max-tokens"
    std::string value;        // its placeholder in --help ("N"); empty for a switch
    std::string help;         // what it does; --help adds "(default X)"
    std::string default_text; // that X; empty: none shown
    // Sets the config from what was given, checked; throws sg::Error naming "--option". Called for
    // absent options too, so a required option (--model) or a default that follows another option
    // (--max-tokens-retry) is handled in its own row.
    std::function<void(VlmAgentConfig&, const GivenValues&)> apply;
    // config.json's key and value when the option changes answers; empty key: not recorded (where and
    // how requests are sent, the key, the cache).
    std::string key;
    std::function<nlohmann::json(const VlmAgentConfig&)> record;
    [[nodiscard]] bool is_switch() const { return value.empty(); }
};

// In --help's order, which is also the order the rows apply in: --no-cache wins over --replay.
std::span<const VlmSetting> vlm_settings();

// Every row applied to config; given(row) says what the command line holds for it. Apply the profile
// first: the options override its choices.
void apply_vlm_settings(VlmAgentConfig& config, const std::function<GivenValues(const VlmSetting&)>& given);

// What changes a VLM run's answers (never the key): config.json's "vlm", which --resume compares.
nlohmann::json vlm_config_json(const VlmAgentConfig& config);

} // namespace sg
