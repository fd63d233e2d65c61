#pragma once
// The things a user can do, shared by the panels, the keyboard shortcuts and the scripted sequence, so
// all three take exactly the same path through the engine.
#include "shell/app_state.h"

namespace sg::ui {

void set_status(AppState& app, const std::string& message);

void open_scene(AppState& app, const std::string& path); // loads on a worker thread
void select_object(AppState& app, int id, bool fly);
void use_scene_query(AppState& app, size_t index); // a query of the scene's queries.jsonl, with its truth
void set_query_text(AppState& app, const std::string& text); // typed text: no known truth

void run_query(AppState& app);          // the current strategy
void compare_strategies(AppState& app); // all five strategies
void cancel_job(AppState& app);
[[nodiscard]] bool busy(const AppState& app); // a scene is loading or a job is running

bool open_results(AppState& app, const std::filesystem::path& path); // false: see app.results.error
void select_case(AppState& app, int row); // loads the case's scene when needed, then runs it
void step_case(AppState& app, int delta, const std::vector<size_t>& visible_rows);
void toggle_tag(AppState& app, ErrorTag tag); // on the current case
void clear_tags(AppState& app);               // the current case's tags and note
void set_note(AppState& app, const std::string& note);
void export_tags_csv(AppState& app); // <results>.tags.csv

void set_workspace(AppState& app, Workspace workspace);

// Once per frame: installs finished scene loads and traces.
void poll(AppState& app);

} // namespace sg::ui
