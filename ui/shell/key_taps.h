#pragma once
// Dear ImGui 1.86 sees a key only as "down when the frame starts" (io.KeysDown, no input queue): a key
// pressed and released between two frames (a quick tap, or any key while a frame is slow or the loop
// waits for events) was lost, so Esc, J / K, the tag digits and Ctrl+shortcuts sometimes did nothing;
// so was a chord whose modifier was let go together with its key. This holds those keys down for exactly
// one frame. Mouse presses the backend latches, but two of them between two frames (a double-click
// during a slow frame) count as one click: that case is made a double-click here.
#include <imgui.h>

#include <vector>

namespace sg::ui {

class KeyTaps {
  public:
    // From the GLFW key callback, which runs before ImGui's backend records the key.
    void on_key(int key, int action);
    void on_mouse_button(int button, int action);
    // After the events of a frame were processed (and the backend's NewFrame), before ImGui::NewFrame,
    // whose clock will read `next_time`: taps are held down, a double press becomes a double-click.
    void before_frame(ImGuiIO& io, double next_time);
    // After the frame: the held taps are released.
    void after_frame(ImGuiIO& io);

  private:
    bool pressed_ = false; // some key went down since the last frame
    int left_presses_ = 0; // of the left mouse button since the last frame
    std::vector<int> released_, held_;
};

} // namespace sg::ui
