#pragma once
// The window's frame around the panels: menu bar, status bar, help overlay (F1) and shortcuts.
#include "shell/app_state.h"

namespace sg::ui {

void menu_bar(AppState& app);
void status_bar(AppState& app);
void help_overlay(AppState& app);
void handle_shortcuts(AppState& app);

} // namespace sg::ui
