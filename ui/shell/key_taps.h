#pragma once
// Dear ImGui 1.86 sees a key only as "down when the frame starts" (io.KeysDown, no input queue): a key
// pressed and released between two frames (a quick tap, or any key while a frame is slow or the loop
// waits for events) was lost, so Esc, J / K, the tag digits and Ctrl+shortcuts sometimes did nothing;
// so was a chord whose modifier was let go together with its key. This holds those keys down for exactly
// one frame. A key pressed after a chord's modifier was let go (Ctrl+A, then "the" typed at once) is
// not part of the chord: it and the characters typed from it wait for the next frame, where Ctrl is up,
// so they are text and not Ctrl+T, Ctrl+H, Ctrl+E. Mouse presses the backend latches, but two of them
// between two frames (a double-click during a slow frame) count as one click: that case is made a
// double-click here.
#include <imgui.h>

#include <vector>

namespace sg::ui {

class KeyTaps {
  public:
    // From the GLFW key callback, which runs before ImGui's backend records the key.
    void on_key(int key, int action);
    void on_char(unsigned codepoint); // from the GLFW char callback, in order with the keys
    void on_mouse_button(int button, int action);
    // After the events of a frame were processed (and the backend's NewFrame), before ImGui::NewFrame,
    // whose clock will read `next_time`: taps are held down, a double press becomes a double-click.
    void before_frame(ImGuiIO& io, double next_time);
    // After the frame: the held taps are released.
    void after_frame(ImGuiIO& io);

    // Keys or characters wait for the next frame: draw it without waiting for an event.
    [[nodiscard]] bool deferred() const {
        return !next_held_.empty() || !next_down_.empty() || !next_chars_.empty();
    }

  private:
    struct Event {
        int key = -1, action = 0; // a key event
        unsigned ch = 0;          // or a character (key -1)
    };
    int left_presses_ = 0;      // of the left mouse button since the last frame
    std::vector<Event> events_; // since the last frame, in order
    std::vector<int> held_;
    // Deferred to the next frame: keys tapped, keys still down, characters.
    std::vector<int> next_held_, next_down_;
    std::vector<unsigned> next_chars_;
};

} // namespace sg::ui
