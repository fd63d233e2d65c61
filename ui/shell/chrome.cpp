#include "shell/chrome.h"

#include <GLFW/glfw3.h>

#include "panels/common.h"
#include "panels/panels.h"
#include "shell/actions.h"
#include "shell/layout.h"
#include "shell/probe.h"
#include "shell/theme.h"
#include "sources/file_listing.h"

#include <cstdio>
#include <iterator>

namespace sg::ui {

namespace {
const char* const kWindows[] = {kSceneWindow,      kQueryWindow,   kView3dWindow, kGroundingWindow,
                                kTranscriptWindow, kCompareWindow, kResultsWindow};

void toggle_theme(AppState& app) {
    app.light_theme = !app.light_theme;
    apply_theme(app.light_theme);
}
} // namespace

void menu_bar(AppState& app) {
    if (!ImGui::BeginMainMenuBar()) return;
    const bool file_menu = ImGui::BeginMenu("File");
    probe_item(app, "menu.file");
    if (file_menu) {
        if (ImGui::MenuItem("Open scene...", "Ctrl+O")) open_file_browser(app, BrowseFor::Scene);
        probe_item(app, "menu.file.open_scene");
        if (ImGui::MenuItem("Open results...", "Ctrl+Shift+O")) open_file_browser(app, BrowseFor::Results);
        probe_item(app, "menu.file.open_results");
        if (ImGui::BeginMenu("Recent scenes", !app.recent.empty())) {
            // Shown by the part of the path that tells them apart; the whole path on hover.
            const auto names = distinguishing_tails(app.recent);
            for (size_t i = 0; i < app.recent.size(); ++i) {
                if (ImGui::MenuItem(names[i].c_str(), nullptr, app.recent[i] == app.scene.path))
                    open_scene(app, app.recent[i]);
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", app.recent[i].c_str());
            }
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Open default scene")) open_scene(app, default_scene_path(app.options.data_dir));
        if (ImGui::MenuItem("Open procedural room")) open_scene(app, kProceduralPath);
        ImGui::Separator();
        if (ImGui::MenuItem("Export...", "Ctrl+E")) app.show_export = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) app.quit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Run")) {
        if (ImGui::MenuItem("Ground the query", "Enter", false, !app.job)) run_query(app);
        if (ImGui::MenuItem("Compare strategies", "Ctrl+Shift+Enter", false, !app.job))
            compare_strategies(app);
        if (ImGui::MenuItem("Cancel", "Esc", false, app.job != nullptr)) cancel_job(app);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        const Workspace ws[] = {Workspace::Inspect, Workspace::Compare, Workspace::Results};
        const char* keys[] = {"Ctrl+1", "Ctrl+2", "Ctrl+3"};
        for (int i = 0; i < 3; ++i)
            if (ImGui::MenuItem((std::string(to_string(ws[i])) + " workspace").c_str(), keys[i],
                                app.workspace == ws[i]))
                set_workspace(app, ws[i]);
        ImGui::Separator();
        for (const char* w : kWindows)
            ImGui::MenuItem(w, nullptr, &app.open[w]);
        ImGui::Separator();
        if (ImGui::MenuItem("Light theme", "Ctrl+T", app.light_theme)) toggle_theme(app);
        ImGui::MenuItem("Help", "F1", &app.show_help);
        ImGui::EndMenu();
    }
    // Where am I: the workspace, scene and agent, at the right end of the bar.
    const std::string where = std::string(to_string(app.workspace)) + "  |  " +
                              (app.scene.scene ? app.scene.scene->name : std::string("no scene")) +
                              "  |  agent " + app.form.agent.name + "   F1 help";
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(where.c_str()).x - 16);
    ImGui::TextDisabled("%s", where.c_str());
    ImGui::EndMainMenuBar();
}

void status_bar(AppState& app) {
    const ImGuiIO& io = ImGui::GetIO();
    const float h = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("##status", nullptr, flags)) {
        if (app.job)
            ImGui::TextColored(to_vec4(colors::anchor), "grounding %zu/%zu ...", app.job->traces().size(),
                               app.job->total());
        else if (app.scene_loading.valid())
            ImGui::TextColored(to_vec4(colors::anchor), "loading %s ...", app.loading_path.c_str());
        else
            ImGui::TextDisabled("ready");
        ImGui::SameLine(ImGui::GetFontSize() * 11.0f);
        ImGui::TextUnformatted(app.status.c_str());
        if (!app.retired.empty()) {
            ImGui::SameLine();
            ImGui::TextDisabled("(%zu cancelled job%s finishing)", app.retired.size(),
                                app.retired.size() > 1 ? "s" : "");
        }
        // What a frame costs to build and draw (the 3D view's render included), not the idle wait.
        char frame[48];
        std::snprintf(frame, sizeof frame, "frame %.1f ms", app.frame_ms);
        ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(frame).x - 12);
        ImGui::TextDisabled("%s", frame);
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void help_overlay(AppState& app) {
    if (!app.show_help) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.96f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove;
    if (!ImGui::Begin(kHelpWindow, &app.show_help, flags)) return ImGui::End();
    app.log.submitted(kHelpWindow);
    static const std::pair<const char*, const char*> keys[] = {
        {"Enter (in Query)", "ground the query with the chosen agent and view"},
        {"Ctrl+Shift+Enter", "compare all five view strategies"},
        {"Esc", "cancel the running job (from anywhere) / close this help"},
        {"Ctrl+L", "type a new query"},
        {"Ctrl+O / Ctrl+Shift+O", "open a scene / a results file or folder (file browser)"},
        {"Ctrl+1 / 2 / 3", "workspace: Inspect / Compare / Results"},
        {"J / K", "next / previous result case (Results)"},
        {"1 2 3 4 5 / 0", "toggle the tag Rel / Cls / View / Loc / Attr / clear tags and note"},
        {"W", "wrong answers only (Results)"},
        {"F / Home", "frame the answer and the truth / home view of the room (3D view)"},
        {"C / X", "ceiling cut / cutaway of the walls facing the camera (3D view)"},
        {"P / R / D", "grounding image: prompted / raw / depth"},
        {"Ctrl+E", "export a figure"},
        {"Ctrl+T", "dark / light theme"},
        {"F1", "this help"},
        {"Ctrl+Q", "quit"},
    };
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        for (const auto& [k, what] : keys) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextColored(app.light_theme ? ImVec4(0.55f, 0.35f, 0.0f, 1.0f) : to_vec4(colors::selected),
                               "%s", k);
            ImGui::TableSetColumnIndex(1);
            ImGui::TextUnformatted(what);
        }
        ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextDisabled("colours in every view");
    const std::pair<ImU32, const char*> legend[] = {
        {colors::candidate, "candidates: objects whose label matched the target phrase"},
        {colors::anchor, "anchors: objects the relation refers to"},
        {colors::predicted, "the answer (right, or the truth is unknown)"},
        {colors::wrong, "the answer, when it is wrong"},
        {colors::truth, "the truth, when it was missed"},
        {colors::selected, "selected in the Scene panel or the 3D view"}};
    for (const auto& [c, what] : legend) {
        colored_dot(c);
        ImGui::SameLine();
        ImGui::TextUnformatted(what);
    }
    ImGui::Separator();
    ImGui::TextDisabled("Mouse in the 3D view: left drag orbit, right drag pan, wheel zoom, click select.");
    ImGui::TextDisabled("The inspector shows ground()'s trace; it computes nothing the CLI does not.");
    ImGui::End();
}

void handle_shortcuts(AppState& app) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_F1)) app.show_help = !app.show_help;
    // Esc cancels from any focus (a text field being edited included: ImGui reverts the edit too); with
    // nothing running it closes the help, then the file browser.
    if (pressed(GLFW_KEY_ESCAPE)) {
        if (app.job)
            cancel_job(app);
        else if (app.show_help)
            app.show_help = false;
        else
            app.show_browser = false;
    }
    if (io.KeyCtrl) {
        if (pressed(GLFW_KEY_1)) set_workspace(app, Workspace::Inspect);
        if (pressed(GLFW_KEY_2)) set_workspace(app, Workspace::Compare);
        if (pressed(GLFW_KEY_3)) set_workspace(app, Workspace::Results);
        if (pressed(GLFW_KEY_E)) app.show_export = !app.show_export;
        if (pressed(GLFW_KEY_T)) toggle_theme(app);
        if (pressed(GLFW_KEY_Q)) app.quit = true;
        if (pressed(GLFW_KEY_O)) open_file_browser(app, io.KeyShift ? BrowseFor::Results : BrowseFor::Scene);
        if (pressed(GLFW_KEY_L)) app.focus_query = true;
        if (io.KeyShift && (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) && !app.job)
            compare_strategies(app);
        return;
    }
    if (io.WantTextInput) return;   // letters belong to the text field being edited
    if (app.open[kResultsWindow]) { // a stray digit elsewhere must not retag the last case
        if (pressed(GLFW_KEY_W)) toggle_wrong_only();
        if (pressed(GLFW_KEY_J)) step_case(app, +1, visible_result_rows());
        if (pressed(GLFW_KEY_K)) step_case(app, -1, visible_result_rows());
        const int tag_keys[] = {GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4, GLFW_KEY_5};
        static_assert(std::size(tag_keys) == kAllTags.size());
        for (size_t i = 0; i < kAllTags.size(); ++i)
            if (pressed(tag_keys[i])) toggle_tag(app, kAllTags[i]);
        if (pressed(GLFW_KEY_0)) clear_tags(app);
    }
    if (pressed(GLFW_KEY_F)) app.trace ? frame_answer_view3d(app) : void(++app.fly_serial);
    if (pressed(GLFW_KEY_X)) toggle_view3d_cutaway();
    if (pressed(GLFW_KEY_HOME)) reset_view3d(app);
    if (pressed(GLFW_KEY_C)) toggle_view3d_ceiling_cut();
    if (pressed(GLFW_KEY_P)) app.image_mode = ImageMode::Prompted;
    if (pressed(GLFW_KEY_R)) app.image_mode = ImageMode::Raw;
    if (pressed(GLFW_KEY_D)) app.image_mode = ImageMode::Depth;
}

} // namespace sg::ui
