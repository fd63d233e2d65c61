#pragma once
// Records where a named widget was drawn (the last ImGui item), in window pixels, into the state file.
// tests/gui_input drives the real window with xdotool and clicks what it finds there, so the test does
// not depend on pixel positions that any layout change would move.
#include "shell/app_state.h"

namespace sg::ui {

inline void probe_item(AppState& app, const std::string& name) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    app.probes[name] = {lo.x, lo.y, hi.x, hi.y};
}

// The current window's rectangle, as "window.<name>".
inline void probe_window(AppState& app, const std::string& name) {
    const ImVec2 lo = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    app.probes["window." + name] = {lo.x, lo.y, lo.x + size.x, lo.y + size.y};
}

} // namespace sg::ui
