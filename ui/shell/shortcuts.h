#pragma once
// Every keyboard shortcut of the inspector, in one table: the key handler acts on it, the help overlay
// (F1) lists it and the state file carries it for the tests that drive the window with real keys.
// A single key (J, 2, C, ...) acts only while no text field has the keyboard: typed into the query
// field, "the jacket 2" is text, not a step, a tag and a ceiling toggle. Ctrl chords, Esc and F1 act
// from anywhere.
#include "shell/app_state.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace sg::ui {

enum class KeyFocus {
    Anywhere,   // also while a text field is being edited
    NotTyping,  // only while no text field is active
    InTheField, // the query field's own key: listed for the help, acted on by the field
};

struct Shortcut {
    const char* keys; // as the help shows them: "Ctrl+Shift+Enter", "J"
    const char* what;
    KeyFocus focus;
    int key = -1; // GLFW_KEY_*; -1: a documentation row (InTheField)
    bool ctrl = false, shift = false;
    bool results_only = false; // acts only while the Results panel is open (a stray digit must not
                               // retag the last case)
    void (*act)(AppState&) = nullptr;
};

// In the order the help lists them.
const std::vector<Shortcut>& shortcuts();

// Whether a text field has the keyboard now (ImGui's WantTextInput), or the query field is taking it
// back after Enter (it lets go for one frame, and a key typed in that frame was a shortcut).
[[nodiscard]] bool typing(const AppState& app);

// Runs the shortcuts whose keys were pressed this frame; before the panels are drawn.
void handle_shortcuts(AppState& app);

// Right after a single-line text field that returned true on Enter (which lets go of the keyboard):
// gives it the keyboard back, so what is typed next goes on into the field.
void keep_focus_after_enter(AppState& app);

// The table as JSON, for the state file: [{"keys", "what", "focus", "key", "ctrl", "shift"}, ...].
nlohmann::json shortcuts_json();

} // namespace sg::ui
