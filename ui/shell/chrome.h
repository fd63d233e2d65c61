#pragma once
// The window's frame around the panels: menu bar, status bar and help overlay (F1); the keys are in
// shell/shortcuts.h.
#include "shell/app_state.h"

namespace sg::ui {

void menu_bar(AppState& app);
void status_bar(AppState& app);
void help_overlay(AppState& app);

} // namespace sg::ui
