// The stale banner: the form's settings differ from those the shown result was made with (another view
// strategy, an ablation, the agent, the query text). Says what changed and re-runs on a click; the
// Query panel's "auto re-run" toggle makes the inspector do it whenever the settings rest.
#include "panels/common.h"
#include "panels/panels.h"
#include "shell/actions.h"
#include "shell/probe.h"
#include "shell/theme.h"

namespace sg::ui {

void stale_banner(AppState& app, const char* id) {
    if (app.stale.empty()) return;
    ImGui::PushID(id);
    std::string what;
    for (const auto& s : app.stale)
        what.append(what.empty() ? "" : ", ").append(s);
    ImGui::PushStyleColor(ImGuiCol_Text, to_vec4(colors::candidate));
    ImGui::TextWrapped("Out of date: %s changed since this result.", what.c_str());
    ImGui::PopStyleColor();
    const bool compared = app.trace_settings == app.compare_settings && !app.compare.empty();
    ImGui::BeginDisabled(app.job != nullptr);
    if (ImGui::SmallButton(compared ? "Re-run the comparison" : "Re-run"))
        compared ? compare_strategies(app) : run_query(app);
    ImGui::EndDisabled();
    probe_item(app, std::string(id) + ".rerun");
    ImGui::PopID();
}

} // namespace sg::ui
