#include "shell/layout.h"

#include "shell/probe.h"
#include "shell/shortcuts.h"

#include <cmath>

namespace sg::ui {

namespace {
struct Slot {
    const char* name;
    float x, y, w, h; // fractions of the work area between the menu bar and the status bar
};

const std::vector<Slot>& slots(Workspace w) {
    static const std::vector<Slot> inspect = {
        {kSceneWindow, 0.0f, 0.0f, 0.2f, 0.52f},       {kQueryWindow, 0.0f, 0.52f, 0.2f, 0.48f},
        {kView3dWindow, 0.2f, 0.0f, 0.4f, 0.62f},      {kGroundingWindow, 0.6f, 0.0f, 0.4f, 0.62f},
        {kTranscriptWindow, 0.2f, 0.62f, 0.8f, 0.38f},
    };
    static const std::vector<Slot> compare = {
        {kQueryWindow, 0.0f, 0.0f, 0.2f, 0.56f},       {kSceneWindow, 0.0f, 0.56f, 0.2f, 0.44f},
        {kCompareWindow, 0.2f, 0.0f, 0.8f, 0.40f},     {kView3dWindow, 0.2f, 0.40f, 0.4f, 0.60f},
        {kTranscriptWindow, 0.6f, 0.40f, 0.4f, 0.60f},
    };
    static const std::vector<Slot> results = {
        {kResultsWindow, 0.0f, 0.0f, 0.4f, 1.0f},      {kGroundingWindow, 0.4f, 0.0f, 0.32f, 0.6f},
        {kView3dWindow, 0.72f, 0.0f, 0.28f, 0.6f},     {kQueryWindow, 0.4f, 0.6f, 0.26f, 0.4f},
        {kTranscriptWindow, 0.66f, 0.6f, 0.34f, 0.4f},
    };
    return w == Workspace::Inspect ? inspect : w == Workspace::Compare ? compare : results;
}

const char* const kDocked[] = {kSceneWindow,      kView3dWindow,  kQueryWindow,  kGroundingWindow,
                               kTranscriptWindow, kCompareWindow, kResultsWindow};
} // namespace

const char* to_string(Workspace w) {
    return w == Workspace::Inspect ? "Inspect" : w == Workspace::Compare ? "Compare" : "Results";
}

std::vector<std::string> workspace_windows(Workspace w) {
    std::vector<std::string> out;
    for (const auto& s : slots(w))
        out.emplace_back(s.name);
    return out;
}

void apply_workspace_visibility(AppState& app) {
    for (const char* n : kDocked)
        app.open[n] = false;
    for (const auto& s : slots(app.workspace))
        app.open[s.name] = true;
}

void place_window(const AppState& app, const char* name) {
    const ImGuiIO& io = ImGui::GetIO();
    const float bar = ImGui::GetFrameHeight();
    const ImVec2 origin(0.0f, bar);
    const ImVec2 area(io.DisplaySize.x, io.DisplaySize.y - 2.0f * bar);
    const ImGuiCond cond = layout_pending(app) ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    for (const auto& s : slots(app.workspace)) {
        if (std::string(s.name) != name) continue;
        const float x0 = std::round(origin.x + s.x * area.x), y0 = std::round(origin.y + s.y * area.y);
        const float x1 = std::round(origin.x + (s.x + s.w) * area.x),
                    y1 = std::round(origin.y + (s.y + s.h) * area.y);
        ImGui::SetNextWindowPos(ImVec2(x0, y0), cond);
        ImGui::SetNextWindowSize(ImVec2(x1 - x0, y1 - y0), cond);
        return;
    }
    // Not part of this workspace: a floating window in the middle.
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_FirstUseEver,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560, 440), ImGuiCond_FirstUseEver);
}

bool panel_shown(AppState& app, const char* name) {
    return app.open[name];
}

bool begin_panel(AppState& app, const char* name, ImGuiWindowFlags flags) {
    place_window(app, name);
    // A panel that appears while a text field has the keyboard (Ctrl+Shift+Enter in the query field
    // opens Compare) leaves it there: the next keys typed are still text.
    if (typing(app)) flags |= ImGuiWindowFlags_NoFocusOnAppearing;
    const bool visible = ImGui::Begin(name, &app.open[name], flags | ImGuiWindowFlags_NoCollapse);
    if (visible) {
        app.log.submitted(name);
        probe_window(app, name);
    }
    return visible;
}

} // namespace sg::ui
