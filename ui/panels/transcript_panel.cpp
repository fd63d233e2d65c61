// Transcript: everything the agent was asked and answered for the current trace, in order: each
// Exchange's request (with the spatial text), raw response, latency, attempts and token counts, plus the
// parse, the label matches and the engine's per-stage times.
#include "panels/common.h"
#include "panels/panels.h"
#include "shell/layout.h"
#include "shell/theme.h"

#include <algorithm>
#include <cstdio>
#include <functional>

namespace sg::ui {

namespace {
// Token counts travel in Exchange::meta under whatever names the agent's server used.
std::string token_summary(const nlohmann::json& meta) {
    std::string out;
    std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j,
                                                                              const std::string& path) {
        if (j.is_object()) {
            for (const auto& [k, v] : j.items())
                walk(v, path.empty() ? k : path + "." + k);
        } else if (j.is_number_integer() && path.find("token") != std::string::npos) {
            out += (out.empty() ? "" : ", ") + path + " " + std::to_string(j.get<long>());
        }
    };
    walk(meta, "");
    return out;
}

void mono_block(const AppState& app, const char* id, const std::string& text, float lines) {
    if (app.fonts.mono) ImGui::PushFont(app.fonts.mono);
    // Prompts are long single lines: wrap them, and size the box to the wrapped text up to `lines`.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float wrap = ImGui::GetContentRegionAvail().x - 2.0f * style.WindowPadding.x - style.ScrollbarSize;
    const float text_h = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y;
    const float h =
        std::min(text_h, lines * ImGui::GetTextLineHeightWithSpacing()) + 2.0f * style.WindowPadding.y;
    ImGui::BeginChild(id, ImVec2(0, h), true);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    if (app.fonts.mono) ImGui::PopFont();
}

void stage_times(const StageTimes& t) {
    const std::pair<const char*, double> stages[] = {
        {"parse", t.parse_ms},   {"match", t.match_ms},           {"view", t.view_ms},
        {"render", t.render_ms}, {"visibility", t.visibility_ms}, {"markers", t.markers_ms},
        {"text", t.text_ms},     {"choose", t.choose_ms}};
    if (!ImGui::BeginTable("times", 9, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) return;
    for (const auto& [name, _] : stages)
        ImGui::TableSetupColumn(name);
    ImGui::TableSetupColumn("total");
    ImGui::TableHeadersRow();
    ImGui::TableNextRow();
    int col = 0;
    for (const auto& [_, ms] : stages) {
        ImGui::TableSetColumnIndex(col++);
        ImGui::Text("%.1f ms", ms);
    }
    ImGui::TableSetColumnIndex(col);
    ImGui::Text("%.1f ms", t.total_ms);
    ImGui::EndTable();
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v)
        s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? "-" : s;
}

void parse_summary(const GroundingTrace& t) {
    ImGui::Text("query: %s", t.query.utterance.c_str());
    ImGui::Text("parse: target \"%s\" -> labels %s", t.parse.target.c_str(), join(t.target_labels).c_str());
    ImGui::Text("       anchors %s -> labels %s%s", join(t.parse.anchors).c_str(),
                join(t.anchor_labels).c_str(),
                t.pseudo_anchor ? "  (none matched: pseudo-anchor = centroid of the candidates)" : "");
    ImGui::Text("%zu candidates, %zu anchors, camera eye (%.2f, %.2f, %.2f) looking at (%.2f, %.2f, %.2f)",
                t.candidate_ids.size(), t.anchor_ids.size(), t.camera.eye.x, t.camera.eye.y, t.camera.eye.z,
                t.camera.target.x, t.camera.target.y, t.camera.target.z);
}

void exchange(const AppState& app, const Exchange& e, size_t i) {
    char header[256];
    const std::string tokens = token_summary(e.meta);
    std::snprintf(header, sizeof header, "%zu. %s   %.0f ms   %d attempt%s%s%s###ex%zu", i + 1,
                  e.stage.c_str(), e.latency_ms, e.attempts, e.attempts == 1 ? "" : "s",
                  tokens.empty() ? "" : "   ", tokens.c_str(), i);
    if (!ImGui::CollapsingHeader(header, ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushID(int(i));
    if (e.attempts > 1) ImGui::TextColored(to_vec4(colors::candidate), "%d retries", e.attempts - 1);
    ImGui::TextDisabled("request");
    ImGui::SameLine();
    if (ImGui::SmallButton("copy##req")) ImGui::SetClipboardText(e.request.c_str());
    mono_block(app, "req", e.request, 8.0f);
    ImGui::TextDisabled("response");
    ImGui::SameLine();
    if (ImGui::SmallButton("copy##resp")) ImGui::SetClipboardText(e.response.c_str());
    mono_block(app, "resp", e.response.empty() ? std::string("(empty)") : e.response, 6.0f);
    if (!e.meta.empty() && ImGui::TreeNode("meta")) {
        mono_block(app, "meta", e.meta.dump(2), 10.0f);
        ImGui::TreePop();
    }
    ImGui::PopID();
}
} // namespace

void transcript_panel(AppState& app) {
    if (!panel_shown(app, kTranscriptWindow)) return;
    if (!begin_panel(app, kTranscriptWindow)) return ImGui::End();
    const GroundingTrace* t = app.trace.get();
    if (!t) {
        ImGui::TextDisabled("No trace yet: the agent's questions and answers appear here after a run.");
        return ImGui::End();
    }
    parse_summary(*t);
    stage_times(t->times);
    if (ImGui::CollapsingHeader("Spatial text (what the agent read)")) {
        if (ImGui::SmallButton("copy##text")) ImGui::SetClipboardText(t->spatial_text.c_str());
        mono_block(app, "spatial", t->spatial_text, 14.0f);
    }
    for (size_t i = 0; i < t->exchanges.size(); ++i)
        exchange(app, t->exchanges[i], i);
    if (!t->choice.reason.empty()) ImGui::TextWrapped("reason: %s", t->choice.reason.c_str());
    ImGui::End();
}

} // namespace sg::ui
