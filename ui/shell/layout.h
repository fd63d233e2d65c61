#pragma once
// Workspaces: fixed window arrangements for the three jobs of the inspector (inspect one query,
// compare strategies, walk through results). Dear ImGui 1.86 has no docking, so a workspace places
// each window at a fixed rectangle of the work area; the user may move them afterwards.
#include "shell/app_state.h"

namespace sg::ui {

inline constexpr const char* kSceneWindow = "Scene";
inline constexpr const char* kView3dWindow = "3D view";
inline constexpr const char* kQueryWindow = "Query";
inline constexpr const char* kGroundingWindow = "Grounding view";
inline constexpr const char* kTranscriptWindow = "Transcript";
inline constexpr const char* kCompareWindow = "Compare";
inline constexpr const char* kResultsWindow = "Results";
inline constexpr const char* kExportWindow = "Export";
inline constexpr const char* kHelpWindow = "Help";
inline constexpr const char* kBrowserWindow = "Open";
inline constexpr const char* kCompareTileWindow = "Compare tile";

const char* to_string(Workspace w);
// Opens the workspace's windows and closes the other docked ones (Export and Help float). Called by
// set_workspace() at once, so a switch made mid-frame (a shortcut, a button) is complete next frame.
void apply_workspace_visibility(AppState& app);
[[nodiscard]] inline bool layout_pending(const AppState& app) {
    return app.layout_applied != app.layout_serial;
}
// The windows a workspace shows, in the order of its slots.
std::vector<std::string> workspace_windows(Workspace w);
// Sets the next window's rectangle: always while a workspace change is pending, else on first use.
void place_window(const AppState& app, const char* name);

// Begins a panel window and records it in the window log. Like ImGui::Begin, it must be paired with
// ImGui::End() whatever it returns; it returns false when the window is collapsed.
bool begin_panel(AppState& app, const char* name, ImGuiWindowFlags flags = 0);
[[nodiscard]] bool panel_shown(AppState& app, const char* name);

} // namespace sg::ui
