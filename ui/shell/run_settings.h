#pragma once
// What a shown result depends on: the query, the agent, the renderer and every result-changing
// grounding option (core's grounding_options_json, the same record `seeground eval` writes to
// config.json). The inspector keeps the settings each result was made with, so it can say when the
// form no longer matches what is on screen (the stale banner) and re-run on request or by itself.
#include "shell/app_state.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sg::ui {

// `all_views`: a Compare result, made under every strategy, so the strategy chosen is not part of it.
[[nodiscard]] nlohmann::json run_settings(const QueryForm& form, bool all_views);
// Top-level names whose values differ ("query", "agent", "options.fam", ...), in a stable order.
[[nodiscard]] std::vector<std::string> changed_settings(const nlohmann::json& shown,
                                                        const nlohmann::json& now);
// The grounding settings (config.json's option keys) in which `options` differ from a run's: a replayed
// case the user changed is no longer what ran.
[[nodiscard]] std::vector<std::string> settings_differing_from_run(const GroundingOptions& options,
                                                                   const RecordedRun& run);

} // namespace sg::ui
