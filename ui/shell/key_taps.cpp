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

void KeyTaps::before_frame(ImGuiIO& io) {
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
