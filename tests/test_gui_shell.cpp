// The inspector's shell without a window: key taps between frames, the stale-result check, the state
// file that tests driving the window read, and workspaces that open complete.
#include "shell/actions.h"
#include "shell/key_taps.h"
#include "shell/layout.h"
#include "shell/run_settings.h"
#include "shell/state_file.h"

#include <GLFW/glfw3.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace sg;
using namespace sg::ui;
namespace fs = std::filesystem;

TEST_CASE("a key pressed and released between two frames is down for exactly one frame") {
    ImGuiIO io; // the fields the backend and KeyTaps write; no context needed
    KeyTaps taps;
    // What GLFW delivers within one wait: press and release of Esc, then Ctrl+2 tapped as a chord.
    for (auto [key, action] : {std::pair{GLFW_KEY_ESCAPE, GLFW_PRESS},
                               {GLFW_KEY_ESCAPE, GLFW_RELEASE},
                               {GLFW_KEY_LEFT_CONTROL, GLFW_PRESS},
                               {GLFW_KEY_2, GLFW_PRESS},
                               {GLFW_KEY_2, GLFW_RELEASE},
                               {GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE}}) {
        taps.on_key(key, action);
        io.KeysDown[key] = action == GLFW_PRESS; // as ImGui's backend records it after us
    }
    taps.before_frame(io, 1.0);
    CHECK(io.KeysDown[GLFW_KEY_ESCAPE]);
    CHECK(io.KeysDown[GLFW_KEY_2]);
    CHECK(io.KeyCtrl);
    taps.after_frame(io);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_ESCAPE]);
    CHECK_FALSE(io.KeyCtrl);
    // A chord split across two frames: Ctrl went down in the first, 2 and both releases in the second.
    taps.on_key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = io.KeyCtrl = true;
    taps.before_frame(io, 1.0);
    taps.after_frame(io);
    CHECK(io.KeyCtrl);
    for (auto [key, action] : {std::pair{GLFW_KEY_2, GLFW_PRESS},
                               {GLFW_KEY_2, GLFW_RELEASE},
                               {GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE}}) {
        taps.on_key(key, action);
        io.KeysDown[key] = action == GLFW_PRESS;
    }
    io.KeyCtrl = false;
    taps.before_frame(io, 1.0);
    CHECK(io.KeysDown[GLFW_KEY_2]);
    CHECK(io.KeyCtrl);
    taps.after_frame(io);
    CHECK_FALSE(io.KeyCtrl);
    // A key held across frames is left to the backend: down until its release arrives.
    taps.on_key(GLFW_KEY_J, GLFW_PRESS);
    io.KeysDown[GLFW_KEY_J] = true;
    taps.before_frame(io, 1.0);
    taps.after_frame(io);
    CHECK(io.KeysDown[GLFW_KEY_J]);
}

TEST_CASE("two presses between two frames make a double-click, one press does not") {
    ImGuiIO io;
    io.MousePos = ImVec2(40, 50);
    io.MouseClickedTime[0] = -10.0;
    KeyTaps taps;
    taps.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS);
    taps.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE);
    taps.before_frame(io, 5.0);
    CHECK(io.MouseClickedTime[0] == -10.0); // a single click: ImGui's own bookkeeping is left alone
    for (int i = 0; i < 2; ++i) {
        taps.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS);
        taps.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE);
    }
    taps.before_frame(io, 6.0);
    CHECK(io.MouseClickedTime[0] == Approx(5.99)); // the first press, just before this frame
    CHECK(io.MouseClickedPos[0].x == 40.0f);
    CHECK(io.MouseClickedPos[0].y == 50.0f);
}

TEST_CASE("the shown result is stale once a result-changing setting differs, and says which") {
    QueryForm form;
    form.text = "the chair by the window";
    const auto shown = run_settings(form, false);
    CHECK(changed_settings(shown, run_settings(form, false)).empty());
    form.options.fam = false;
    CHECK(changed_settings(shown, run_settings(form, false)) == std::vector<std::string>{"fam"});
    form.options.fam = true;
    form.options.view = ViewStrategy::BirdsEye;
    CHECK(changed_settings(shown, run_settings(form, false)) == std::vector<std::string>{"view"});
    // A comparison ran every strategy: choosing another one does not make it stale.
    QueryForm before = form;
    before.options.view = ViewStrategy::QueryAligned;
    CHECK(changed_settings(run_settings(before, true), run_settings(form, true)).empty());
    form.agent.name = "vlm";
    form.text = "another query";
    CHECK(changed_settings(shown, run_settings(form, false)) ==
          std::vector<std::string>{"agent", "view", "query"});
}

TEST_CASE("a workspace opens complete at once and closes the other workspaces' panels") {
    AppState app;
    set_workspace(app, Workspace::Results);
    for (const auto& w : workspace_windows(Workspace::Results))
        CHECK(app.open[w]);
    CHECK_FALSE(app.open[kSceneWindow]);
    CHECK(layout_pending(app));
    set_workspace(app, Workspace::Compare);
    CHECK(app.open[kCompareWindow]);
    CHECK_FALSE(app.open[kResultsWindow]);
    CHECK_FALSE(app.open[kGroundingWindow]);
    set_workspace(app, Workspace::Inspect);
    CHECK_FALSE(app.open[kCompareWindow]);
    for (const auto& w : workspace_windows(Workspace::Inspect))
        CHECK(app.open[w]);
}

TEST_CASE("the state file is rewritten when the state changes and only then") {
    const fs::path file = fs::temp_directory_path() / "sg_gui_state" / "state.json";
    fs::create_directories(file.parent_path());
    fs::remove(file);
    AppState app;
    set_workspace(app, Workspace::Compare);
    app.form.text = "the lamp";
    app.probes["query.run"] = {10, 20, 60, 40};
    StateFile sf(file);
    CHECK(sf.update(app));
    CHECK_FALSE(sf.update(app)); // nothing changed
    auto read = [&] { return nlohmann::json::parse(std::ifstream(file)); };
    auto j = read();
    CHECK(j["workspace"] == "Compare");
    CHECK(j["query"]["text"] == "the lamp");
    CHECK(j["job"].is_null());
    CHECK(j["items"]["query.run"] == nlohmann::json{10, 20, 60, 40});
    CHECK(j["serial"] == 1);
    app.cancelled_jobs = 2;
    CHECK(sf.update(app));
    j = read();
    CHECK(j["cancelled_jobs"] == 2);
    CHECK(j["serial"] == 2);
}

TEST_CASE("a run with a field out of range is refused with the CLI's message, no job started",
          "[gui][hardening]") {
    AppState app;
    Scene s;
    s.name = "one_box";
    Object o;
    o.id = 1;
    o.label = "bed";
    o.box = Box{{0, 0, 0.5f}, {2, 2, 1}};
    s.objects.push_back(o);
    app.scene.scene = std::make_shared<const Scene>(s);
    set_query_text(app, "the bed");
    app.form.options.view_options.fov_y_deg = 1e30f; // a slider's Ctrl+click typed value is not clamped
    run_query(app);
    CHECK_FALSE(app.job);
    CHECK(app.job_error.find("fov") != std::string::npos);
    app.form.options.view_options.fov_y_deg = 90.0f;
    run_query(app);
    CHECK(app.job);
    cancel_job(app);
}

TEST_CASE("keys typed right after a chord wait for the next frame, without its modifier") {
    ImGuiIO io;
    KeyTaps taps;
    // Ctrl+A, then "th" typed at once, all between two frames (a quick typist, a slow frame).
    auto key = [&](int k, int action) {
        taps.on_key(k, action);
        io.KeysDown[k] = action == GLFW_PRESS; // as ImGui's backend records it after us
    };
    auto type = [&](int k, char c) {
        key(k, GLFW_PRESS);
        taps.on_char(unsigned(c));
        io.InputQueueCharacters.push_back(ImWchar(c)); // the backend's char callback
        key(k, GLFW_RELEASE);
    };
    key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
    key(GLFW_KEY_A, GLFW_PRESS);
    key(GLFW_KEY_A, GLFW_RELEASE);
    key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
    type(GLFW_KEY_T, 't');
    type(GLFW_KEY_H, 'h');
    taps.before_frame(io, 1.0);
    CHECK(io.KeyCtrl); // the chord, complete
    CHECK(io.KeysDown[GLFW_KEY_A]);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_T]); // not Ctrl+T
    CHECK_FALSE(io.KeysDown[GLFW_KEY_H]);
    CHECK(io.InputQueueCharacters.Size == 0); // ImGui drops characters typed with Ctrl down
    CHECK(taps.deferred());
    taps.after_frame(io);
    io.InputQueueCharacters.resize(0);
    taps.before_frame(io, 1.1); // the next frame: the letters, Ctrl up
    CHECK_FALSE(io.KeyCtrl);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_A]);
    CHECK(io.KeysDown[GLFW_KEY_T]);
    CHECK(io.KeysDown[GLFW_KEY_H]);
    REQUIRE(io.InputQueueCharacters.Size == 2);
    CHECK(io.InputQueueCharacters[0] == 't');
    CHECK(io.InputQueueCharacters[1] == 'h');
    CHECK_FALSE(taps.deferred());
    taps.after_frame(io);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_T]);
    // Ctrl pressed again after the split and let go before the next frame is no stuck Ctrl.
    key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
    key(GLFW_KEY_A, GLFW_PRESS);
    key(GLFW_KEY_A, GLFW_RELEASE);
    key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
    type(GLFW_KEY_X, 'x');
    key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS); // still down when the frame starts
    taps.before_frame(io, 1.2);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_X]);
    taps.after_frame(io);
    key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
    taps.before_frame(io, 1.3);
    CHECK(io.KeysDown[GLFW_KEY_X]);
    taps.after_frame(io);
    CHECK_FALSE(io.KeyCtrl);
    CHECK_FALSE(io.KeysDown[GLFW_KEY_LEFT_CONTROL]);
}
