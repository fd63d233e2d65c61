#include "shell/run_settings.h"

#include "pipeline/grounding_settings.h"

namespace sg::ui {

nlohmann::json run_settings(const QueryForm& form, bool all_views) {
    nlohmann::json options = grounding_options_json(form.options);
    if (all_views) options.erase("view");
    const AgentSettings& a = form.agent;
    nlohmann::json agent = {{"name", a.name}};
    if (a.name == "vlm") agent.update({{"endpoint", a.endpoint}, {"model", a.model}, {"cache", a.cache}});
    if (a.name == "replay")
        agent.update({{"target", form.replay.target}, {"chosen_id", form.replay.chosen_id.value_or(-1)}});
    return {{"query", form.text}, {"agent", agent}, {"renderer", form.backend}, {"options", options}};
}

std::vector<std::string> changed_settings(const nlohmann::json& shown, const nlohmann::json& now) {
    std::vector<std::string> out;
    for (const auto& [key, value] : now.items()) {
        if (shown.contains(key) && shown[key] == value) continue;
        if (key == "options" && value.is_object() && shown.contains(key)) {
            for (const auto& [name, v] : value.items())
                if (!shown[key].contains(name) || shown[key][name] != v) out.push_back(name);
            continue;
        }
        out.push_back(key);
    }
    return out;
}

std::vector<std::string> settings_differing_from_run(const GroundingOptions& options,
                                                     const RecordedRun& run) {
    const nlohmann::json now = grounding_options_json(options), ran = grounding_options_json(run.options);
    std::vector<std::string> out;
    for (const auto& [key, value] : ran.items())
        if (!now.contains(key) || now[key] != value) out.push_back(key);
    return out;
}

} // namespace sg::ui
