#include "shell/key_taps.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace sg::ui {

namespace {
// As the backend computes them in its key callback.
void update_modifiers(ImGuiIO& io) {
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}
} // namespace

namespace {
bool is_modifier(int key) {
    return key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL || key == GLFW_KEY_LEFT_SHIFT ||
           key == GLFW_KEY_RIGHT_SHIFT || key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT ||
           key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER;
}
} // namespace

void KeyTaps::on_key(int key, int action) {
    if (key < 0 || key >= int(sizeof(ImGuiIO::KeysDown) / sizeof(bool))) return;
    if (action == GLFW_PRESS || action == GLFW_RELEASE) events_.push_back({key, action, 0});
}

void KeyTaps::on_char(unsigned codepoint) {
    events_.push_back({-1, 0, codepoint});
}

void KeyTaps::on_mouse_button(int button, int action) {
    if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS) ++left_presses_;
}

void KeyTaps::before_frame(ImGuiIO& io, double next_time) {
    // ImGui makes a click a double-click when the previous one was recent and close by: let the first
    // of the two presses it never saw be that previous click, just before this frame, right here.
    if (left_presses_ >= 2) {
        io.MouseClickedTime[0] = next_time - 0.01;
        io.MouseClickedPos[0] = io.MousePos;
    }
    left_presses_ = 0;
    // What the last frame put off comes first: its taps held down, its keys down, its characters typed
    // before this frame's.
    std::vector<int> held = std::move(next_held_);
    for (int key : next_down_) {
        const bool let_go = std::any_of(events_.begin(), events_.end(), [key](const Event& e) {
            return e.key == key && e.action == GLFW_RELEASE;
        });
        if (let_go) {
            // Released since: a tap, down for this frame only; a bare modifier tap does nothing, and held
            // it would make a chord of the keys put off with it.
            if (!is_modifier(key)) held.push_back(key);
        } else
            io.KeysDown[key] = true;
    }
    for (size_t i = 0; i < next_chars_.size(); ++i)
        io.InputQueueCharacters.insert(io.InputQueueCharacters.begin() + int(i), ImWchar(next_chars_[i]));
    next_held_.clear(), next_down_.clear(), next_chars_.clear();

    // The split: the first key pressed after a modifier was let go (and not pressed again).
    size_t split = events_.size();
    std::vector<int> modifiers_up;
    for (size_t i = 0; i < events_.size() && split == events_.size(); ++i) {
        const Event& e = events_[i];
        if (e.key < 0) continue;
        if (is_modifier(e.key))
            if (e.action == GLFW_RELEASE)
                modifiers_up.push_back(e.key);
            else
                std::erase(modifiers_up, e.key);
        else if (e.action == GLFW_PRESS && !modifiers_up.empty())
            split = i;
    }
    // Before it: keys released since the last frame stay down for this one when a key went down
    // meanwhile: the tap itself, and the modifier of a chord (Ctrl+2) let go together with its key.
    bool pressed = false;
    std::vector<int> released;
    for (size_t i = 0; i < split; ++i) {
        const Event& e = events_[i];
        if (e.key < 0) continue;
        if (e.action == GLFW_PRESS) {
            pressed = true;
            std::erase(released, e.key); // down again: its own release will come
        } else if (std::find(released.begin(), released.end(), e.key) == released.end()) {
            released.push_back(e.key);
        }
    }
    if (pressed) held.insert(held.end(), released.begin(), released.end());
    // After it: put off to the next frame (the backend has already recorded them: undo that here).
    int chars = 0;
    for (size_t i = split; i < events_.size(); ++i) {
        const Event& e = events_[i];
        if (e.key < 0) {
            next_chars_.push_back(e.ch);
            ++chars;
        } else if (e.action == GLFW_PRESS) {
            std::vector<int>& to = io.KeysDown[e.key] ? next_down_ : next_held_;
            if (std::find(to.begin(), to.end(), e.key) == to.end()) to.push_back(e.key);
            io.KeysDown[e.key] = false;
        }
    }
    const int queued = io.InputQueueCharacters.Size;
    if (chars > 0 && chars <= queued)
        io.InputQueueCharacters.erase(io.InputQueueCharacters.begin() + (queued - chars),
                                      io.InputQueueCharacters.end());
    events_.clear();

    held_ = std::move(held);
    for (int key : held_)
        io.KeysDown[key] = true;
    update_modifiers(io);
}

void KeyTaps::after_frame(ImGuiIO& io) {
    for (int key : held_)
        io.KeysDown[key] = false;
    held_.clear();
    update_modifiers(io);
}

} // namespace sg::ui
