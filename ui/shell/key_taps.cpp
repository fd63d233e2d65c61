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

void KeyTaps::on_key(int key, int action) {
    if (key < 0 || key >= int(sizeof(ImGuiIO::KeysDown) / sizeof(bool))) return;
    if (action == GLFW_PRESS) {
        pressed_ = true;
        std::erase(released_, key); // down again: its own release will come
    } else if (action == GLFW_RELEASE &&
               std::find(released_.begin(), released_.end(), key) == released_.end()) {
        released_.push_back(key);
    }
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
    // Keys released since the last frame stay down for this one when a key went down meanwhile: the
    // tap itself, and the modifier of a chord (Ctrl+2) let go together with its key.
    if (pressed_) held_ = released_;
    for (int key : held_)
        io.KeysDown[key] = true;
    if (!held_.empty()) update_modifiers(io);
    pressed_ = false;
    released_.clear();
}

void KeyTaps::after_frame(ImGuiIO& io) {
    if (held_.empty()) return;
    for (int key : held_)
        io.KeysDown[key] = false;
    held_.clear();
    update_modifiers(io);
}

} // namespace sg::ui
