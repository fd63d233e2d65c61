#include "pipeline/view_trim.h"

#include <algorithm>
#include <cmath>

namespace sg {

namespace {
// A row or column this empty at the image's edge is background to cut off.
constexpr float kEmptyEdge = 0.15f;
// A seen target with fewer probe pixels than this keeps its margin on every side.
constexpr int kSmallTargetPx = 8;
// Rounds of re-aiming: each removes most of what is left, and costs one probe.
constexpr int kRounds = 6;
// When even the targets' window is too empty (a tall curtain's top meets the empty band above its cut
// wall; a room's cabinets spread over an outline that is not a rectangle), the crop may cut into a target
// as long as it keeps this share of the target's probe pixels: enough for its shape and its marker.
constexpr float kKeptOfTarget = 0.75f;
// Rounds of that cutting, a probe each: the second reads the magnified look the first one made.
constexpr int kPeelRounds = 2;

struct Window {
    int left, top, right, bottom; // [left, right) x [top, bottom) in probe pixels
};

float empty_share(const ProbeLook& l, int x0, int x1, int y0, int y1) {
    int empty = 0, all = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            empty += l.empty[size_t(y) * l.width + x], ++all;
    return all ? float(empty) / float(all) : 0.0f;
}

// The probe's window without its empty edge rows and columns.
Window content_window(const ProbeLook& l) {
    Window w{0, 0, l.width, l.height};
    while (w.top < w.bottom - 1 && empty_share(l, 0, l.width, w.top, w.top + 1) > kEmptyEdge)
        ++w.top;
    while (w.bottom > w.top + 1 && empty_share(l, 0, l.width, w.bottom - 1, w.bottom) > kEmptyEdge)
        --w.bottom;
    while (w.left < w.right - 1 && empty_share(l, w.left, w.left + 1, w.top, w.bottom) > kEmptyEdge)
        ++w.left;
    while (w.right > w.left + 1 && empty_share(l, w.right - 1, w.right, w.top, w.bottom) > kEmptyEdge)
        --w.right;
    return w;
}

// A target's rectangle with the margin a crop keeps around it, inside the probe image.
Window with_margin(const ProbeLook& l, const ProbeLook::Rect& r) {
    const int m = std::max(2, l.width / 16);
    return Window{std::max(0, r.x0 - m), std::max(0, r.y0 - m), std::min(l.width, r.x1 + m),
                  std::min(l.height, r.y1 + m)};
}

bool is_whole(const ProbeLook& l, const Window& w) {
    return w.left == 0 && w.top == 0 && w.right == l.width && w.bottom == l.height;
}

// The content window grown to hold every seen target with a margin (they are what the view is for), or,
// when even that leaves too much background, the targets' window alone.
Window keep_targets(const ProbeLook& l, Window w, bool targets_only) {
    if (l.x0 >= l.x1) return w;
    auto unite = [](const Window& a, const Window& b) {
        return Window{std::min(a.left, b.left), std::min(a.top, b.top), std::max(a.right, b.right),
                      std::max(a.bottom, b.bottom)};
    };
    // The targets' rectangle with a margin, but none into what is empty anyway (the band above the
    // walls over a tall target's top).
    const ProbeLook::Rect all{l.x0, l.y0, l.x1, l.y1};
    Window t = with_margin(l, all);
    if (empty_share(l, t.left, t.right, t.top, all.y0) > kEmptyEdge) t.top = all.y0;
    if (empty_share(l, t.left, t.right, all.y1, t.bottom) > kEmptyEdge) t.bottom = all.y1;
    if (empty_share(l, t.left, all.x0, t.top, t.bottom) > kEmptyEdge) t.left = all.x0;
    if (empty_share(l, all.x1, t.right, t.top, t.bottom) > kEmptyEdge) t.right = all.x1;
    // ...except around a target that shows so little that its marker needs the room.
    for (size_t k = 0; k < l.rects.size(); ++k)
        if (l.seen[k] > 0 && l.seen[k] < kSmallTargetPx) t = unite(t, with_margin(l, l.rects[k]));
    return targets_only ? t : unite(w, t);
}

// The empty share of probe row (or column) `line` across [from, to) of the other axis; a line past the
// image's edge reads as the edge line itself: the scene goes on beyond the frame as it ends there (the
// floor before an inside eye), and the re-aimed camera will show it.
float line_empty(const ProbeLook& l, bool row, int line, int from, int to) {
    line = std::clamp(line, 0, (row ? l.height : l.width) - 1);
    return row ? empty_share(l, from, to, line, line + 1) : empty_share(l, line, line + 1, from, to);
}

// Grows [lo, hi) to `want` lines, a line at a time on the side whose next line holds more of the scene,
// so a view short of height takes in more floor instead of the empty band above its cut walls.
void grow_toward_scene(const ProbeLook& l, bool rows, int& lo, int& hi, int want, int from, int to) {
    float lo_next = line_empty(l, rows, lo - 1, from, to), hi_next = line_empty(l, rows, hi, from, to);
    while (hi - lo < want) {
        if (lo_next <= hi_next)
            lo_next = line_empty(l, rows, --lo - 1, from, to);
        else
            hi_next = line_empty(l, rows, ++hi, from, to);
    }
}

// A window no thinner than 1:2 either way; it may reach past the probe image (aim_at_window turns the
// camera to it).
Window within_aspect(const ProbeLook& l, Window w) {
    grow_toward_scene(l, true, w.top, w.bottom, (w.right - w.left + 1) / 2, w.left, w.right);
    grow_toward_scene(l, false, w.left, w.right, (w.bottom - w.top + 1) / 2, std::max(0, w.top),
                      std::min(l.height, w.bottom));
    return w;
}

// The camera whose image is (about) the window cropped out of this one's: turned toward the window's
// centre, with its focal length kept and its image the window's size (at_asked_size then magnifies it to
// the asked size), so the picture may come out wider than it is tall.
Camera aim_at_window(const Camera& c, const Window& w, int probe_w, int probe_h) {
    const float sx = float(c.width) / float(probe_w), sy = float(c.height) / float(probe_h);
    const glm::vec3 centre =
        c.unproject({0.5f * float(w.left + w.right) * sx, 0.5f * float(w.top + w.bottom) * sy, 1.0f});
    Camera out = c;
    const glm::vec3 f = glm::normalize(centre - c.eye);
    out.target = c.eye + f * glm::length(c.target - c.eye);
    out.up = std::abs(f.z) > 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    out.width = std::max(1, int(std::lround(float(w.right - w.left) * sx)));
    out.height = std::max(1, int(std::lround(float(w.bottom - w.top) * sy)));
    const float focal = c.focal_px();
    out.fov_y_deg = glm::degrees(2.0f * std::atan(0.5f * float(out.height) / focal));
    return out;
}

// The cut window drawn with its longer side at the asked size (--size): the same field of view, more
// pixels, so the crop magnifies what is left instead of handing the agent a smaller picture.
TrimResult at_asked_size(TrimResult trimmed, const Camera& asked) {
    Camera& c = trimmed.camera;
    const float scale = float(std::max(asked.width, asked.height)) / float(std::max(c.width, c.height));
    c.width = std::max(1, int(std::lround(float(c.width) * scale)));
    c.height = std::max(1, int(std::lround(float(c.height) * scale)));
    return trimmed; // fov_y_deg is the window's: unchanged by the scale
}

// Whether the window keeps kKeptOfTarget of every seen target's probe pixels, a pixel in from each cut
// edge (a probe pixel on the edge may fall outside the full-size image), and a small target whole with
// its margin, as the targets' window does.
bool keeps_enough(const ProbeLook& l, const Window& w) {
    const int left = w.left + (w.left > 0), top = w.top + (w.top > 0);
    const int right = w.right - (w.right < l.width), bottom = w.bottom - (w.bottom < l.height);
    for (size_t k = 0; k < l.seen.size(); ++k) {
        if (l.seen[k] == 0) continue;
        if (l.seen[k] < kSmallTargetPx) {
            const Window need = with_margin(l, l.rects[k]);
            if (need.left < w.left || need.top < w.top || need.right > w.right || need.bottom > w.bottom)
                return false;
            continue;
        }
        int inside = 0;
        for (int idx : l.seen_pixels[k]) {
            const int x = idx % l.width, y = idx / l.width;
            inside += x >= left && x < right && y >= top && y < bottom;
        }
        if (float(inside) < kKeptOfTarget * float(l.seen[k])) return false;
    }
    return true;
}

// The probe's window with edge lines peeled off, the emptiest first, while the one peeled is emptier than
// the window (so its empty share falls), the window stays within 1:2 and keeps enough of every seen
// target, until the share is max_background.
Window peel_empty_edges(const ProbeLook& l, float max_background) {
    Window w{0, 0, l.width, l.height};
    for (float share; (share = empty_share(l, w.left, w.right, w.top, w.bottom)) > max_background;) {
        const Window peeled[4] = {{w.left, w.top + 1, w.right, w.bottom},
                                  {w.left, w.top, w.right, w.bottom - 1},
                                  {w.left + 1, w.top, w.right, w.bottom},
                                  {w.left, w.top, w.right - 1, w.bottom}};
        const float line[4] = {empty_share(l, w.left, w.right, w.top, w.top + 1),
                               empty_share(l, w.left, w.right, w.bottom - 1, w.bottom),
                               empty_share(l, w.left, w.left + 1, w.top, w.bottom),
                               empty_share(l, w.right - 1, w.right, w.top, w.bottom)};
        int best = -1;
        for (int side = 0; side < 4; ++side) {
            const Window& p = peeled[side];
            const int width = p.right - p.left, height = p.bottom - p.top;
            if (line[side] <= share || width < 1 || height < 1 || width > 2 * height || height > 2 * width)
                continue;
            if ((best < 0 || line[side] > line[best]) && keeps_enough(l, p)) best = side;
        }
        if (best < 0) break;
        w = peeled[best];
    }
    return w;
}

// Every target seen before still seen, by at least half its pixels up to 4 (2 of 4: a probe pixel or
// two come and go with the re-aim at a target's edge).
bool keeps_seen(const std::vector<int>& before, const std::vector<int>& after) {
    for (size_t k = 0; k < before.size(); ++k)
        if (before[k] > 0 && after[k] < (std::min(before[k], 4) + 1) / 2) return false;
    return true;
}
} // namespace

TrimResult trim_background(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& camera,
                           Renderer& renderer, float max_background) {
    return trim_background(probe, targets, camera, probe_look(probe, targets, camera, renderer), renderer,
                           max_background);
}

TrimResult trim_background(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& camera,
                           ProbeLook look, Renderer& renderer, float max_background) {
    TrimResult out{camera, 0.0f, 0.0f};
    out.background_before = out.background_after = look.background;
    bool targets_only = false;
    for (int round = 0; round < kRounds && look.background > max_background; ++round) {
        const Window w = within_aspect(look, keep_targets(look, content_window(look), targets_only));
        const bool whole = is_whole(look, w);
        const Camera next = aim_at_window(out.camera, w, look.width, look.height);
        const ProbeLook again = whole ? look : probe_look(probe, targets, next, renderer);
        if (whole || !keeps_seen(look.seen, again.seen) || again.background >= look.background) {
            if (targets_only) break;
            targets_only = true; // the edges alone gave nothing: zoom to the targets
            continue;
        }
        out.camera = next;
        look = again;
        out.background_after = look.background;
    }
    for (int round = 0; round < kPeelRounds && look.background > max_background; ++round) {
        const Window w = peel_empty_edges(look, max_background);
        if (is_whole(look, w)) break;
        const Camera next = aim_at_window(out.camera, w, look.width, look.height);
        const ProbeLook again = probe_look(probe, targets, next, renderer);
        if (!keeps_seen(look.seen, again.seen) || again.background >= look.background) break;
        out.camera = next;
        look = again;
        out.background_after = look.background;
    }
    if (look.x0 < look.x1) out.background_in_targets = empty_share(look, look.x0, look.x1, look.y0, look.y1);
    return at_asked_size(out, camera);
}

} // namespace sg
