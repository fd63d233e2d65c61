#pragma once
// What the panels share: the open scene, the query form, the traces ground() returned, the results
// session and the presentation switches. State that only one panel needs stays in that panel's file.
#include "inspector.h"
#include "jobs/grounding_job.h"
#include "jobs/replay_agent.h"
#include "render/gl_table.h"
#include "results/results_file.h"
#include "results/tags.h"
#include "shell/window_log.h"
#include "sources/scene_source.h"

#include <imgui.h>

#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg::ui {

enum class Workspace { Inspect, Compare, Results };
enum class ImageMode { Prompted, Raw, Depth };

struct QueryForm {
    std::string text;
    std::string query_id = "gui";
    std::optional<int> truth_id; // known when the query came from queries.jsonl or a results row
    std::string truth_source;
    AgentSettings agent;
    GroundingOptions options;
    RecordedAnswer replay;        // what the "replay" agent answers
    std::string backend = "auto"; // the worker's headless renderer: auto | cpu | osmesa
    // The script's answer when the chosen agent cannot be built (this binary has no agents yet).
    std::optional<RecordedAnswer> fallback;
};

struct ResultsSession {
    std::filesystem::path path;
    std::vector<ResultRow> rows;
    TagStore tags;
    int current = -1; // index into rows
    std::string scene_root;
    std::string error;
};

struct Fonts {
    ImFont* ui = nullptr;
    ImFont* mono = nullptr;
};

struct AppState {
    InspectorOptions options;

    LoadedScene scene; // scene.scene is null until the first load finishes
    std::future<LoadedScene> scene_loading;
    std::vector<std::future<LoadedScene>> abandoned_loads; // superseded; dropped once they are done
    std::string loading_path, scene_error;
    std::vector<std::string> recent;
    int selected_id = -1;
    int fly_serial = 0;          // bumped to ask the 3D view to fly to selected_id
    int frame_scene_serial = 0;  // bumped to ask the 3D view to frame the whole scene
    bool run_after_load = false; // a results case waits for its scene before it runs

    QueryForm form;
    std::shared_ptr<const GroundingTrace> trace; // what Grounding view and Transcript show
    std::optional<int> trace_truth, job_truth;   // the truth of the query each was run for
    std::vector<std::shared_ptr<const GroundingTrace>> compare;
    std::string compare_utterance;
    std::optional<int> compare_truth;
    std::unique_ptr<GroundingJob> job;
    std::vector<std::unique_ptr<GroundingJob>> retired; // cancelled; their threads still finishing
    std::string job_error;
    int trace_serial = 0; // bumped whenever `trace` changes, so views re-upload textures

    ResultsSession results;

    Workspace workspace = Workspace::Inspect;
    bool layout_pending = true; // apply the workspace's window rectangles on the next frame
    std::map<std::string, bool> open;
    ImageMode image_mode = ImageMode::Prompted;
    std::optional<int> forced_hover; // scripts show a marker's tooltip as if the mouse were on it
    bool light_theme = false, show_help = false, show_export = false;
    bool focus_query = false;
    Fonts fonts;
    GetProcAddress get_proc;           // the window's GL loader, for the 3D view's renderer
    const GlTable* gl_table = nullptr; // the window's table, made current again after each render
    WindowLog log;
    std::string status;
    double status_time = 0.0;
    double now = 0.0; // seconds since start, for status fading and progress
    int frame = 0;
    bool animating = false;           // a view is mid-flight: keep drawing frames without input
    std::vector<std::string> dropped; // paths dropped on the window, handled next frame
    bool quit = false;
};

} // namespace sg::ui
