#include "synth/layout.h"

#include <algorithm>
#include <cmath>

namespace sg::synth {

glm::vec2 front_dir(int yaw) {
    static const glm::vec2 dirs[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
    return dirs[((yaw % 4) + 4) % 4];
}

glm::vec2 wall_inward(int wall) {
    static const glm::vec2 dirs[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    return dirs[((wall % 4) + 4) % 4];
}

int yaw_facing(glm::vec2 dir) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
        if (glm::dot(front_dir(k), dir) > glm::dot(front_dir(best), dir)) best = k;
    return best;
}

bool boxes_overlap(const Box& a, const Box& b, float eps) {
    const glm::vec3 lo = glm::max(a.min(), b.min()), hi = glm::min(a.max(), b.max());
    return hi.x - lo.x > eps && hi.y - lo.y > eps && hi.z - lo.z > eps;
}

Box Layout::box_of(const Piece& p, int yaw, const glm::vec3& origin) {
    const glm::vec3 s = p.model->size;
    const glm::vec2 half = (yaw % 2 == 0) ? glm::vec2(s.x, s.y) * 0.5f : glm::vec2(s.y, s.x) * 0.5f;
    return Box::from_min_max({origin.x - half.x, origin.y - half.y, origin.z},
                             {origin.x + half.x, origin.y + half.y, origin.z + s.z});
}

bool Layout::fits(const Box& b) const {
    const float eps = 0.001f;
    const glm::vec3 lo = b.min(), hi = b.max();
    if (lo.x < -eps || lo.y < -eps || lo.z < -eps) return false;
    if (hi.x > room_.width + eps || hi.y > room_.depth + eps || hi.z > room_.height + eps) return false;
    for (const auto& it : items_)
        if (boxes_overlap(b, it.box)) return false;
    for (const auto& k : keep_out_)
        if (boxes_overlap(b, k)) return false;
    return true;
}

std::optional<int> Layout::add(const Piece& p, int yaw, const glm::vec3& origin, int wall, int support) {
    const Box b = box_of(p, yaw, origin);
    if (!fits(b)) return std::nullopt;
    Placed placed;
    placed.id = int(items_.size());
    placed.piece = p;
    placed.yaw = ((yaw % 4) + 4) % 4;
    placed.origin = origin;
    placed.box = b;
    placed.wall = wall;
    placed.support = support;
    items_.push_back(std::move(placed));
    return items_.back().id;
}

std::optional<int> Layout::against_wall(const Piece& p, int wall, float t, std::optional<float> z0) {
    const int yaw = (wall + 2) % 4;
    const float half_depth = p.model->size.y * 0.5f + 0.01f;
    glm::vec2 c;
    switch (wall) {
    case 0:
        c = {t, half_depth};
        break;
    case 1:
        c = {room_.width - half_depth, t};
        break;
    case 2:
        c = {t, room_.depth - half_depth};
        break;
    default:
        c = {half_depth, t};
        break;
    }
    return add(p, yaw, {c.x, c.y, z0.value_or(p.elevation)}, wall);
}

std::optional<int> Layout::along_walls(const Piece& p, Rng& rng, std::vector<int> walls, int tries) {
    if (walls.empty()) walls = {0, 1, 2, 3};
    const float half = p.model->size.x * 0.5f + 0.01f;
    for (int i = 0; i < tries; ++i) {
        const int wall = rng.pick(walls);
        const float len = room_.wall_length(wall);
        if (len < 2 * half) continue;
        // Half the tries snap to a corner: furniture in rooms hugs corners.
        float t = float(rng.uniform(half, len - half));
        if (rng.chance(0.3)) t = rng.chance(0.5) ? half + 0.01f : len - half - 0.01f;
        if (auto id = against_wall(p, wall, t)) return id;
    }
    return std::nullopt;
}

std::optional<int> Layout::beside(int anchor, const Piece& p, int side, float gap) {
    const Placed& a = item(anchor);
    // A viewer facing the anchor looks along -front; their right is (-front.y, front.x).
    const glm::vec2 f = front_dir(a.yaw);
    const glm::vec2 right(-f.y, f.x);
    const float half_a = a.piece.model->size.x * 0.5f, half_p = p.model->size.x * 0.5f;
    const glm::vec2 back = -front_dir(a.yaw);
    const float back_a = a.piece.model->size.y * 0.5f, back_p = p.model->size.y * 0.5f;
    const glm::vec2 c =
        glm::vec2(a.box.center) + right * float(side) * (half_a + gap + half_p) + back * (back_a - back_p);
    return add(p, a.yaw, {c.x, c.y, p.elevation}, a.wall);
}

std::optional<int> Layout::flank(int anchor, const Piece& p, int side, float gap) {
    const Placed& a = item(anchor);
    const glm::vec2 f = front_dir(a.yaw);
    const glm::vec2 right(-f.y, f.x);
    const glm::vec2 out = right * float(side);
    const glm::vec2 c =
        glm::vec2(a.box.center) + out * (a.piece.model->size.x * 0.5f + gap + p.model->size.y * 0.5f);
    return add(p, yaw_facing(-out), {c.x, c.y, 0.0f});
}

std::optional<int> Layout::in_front(int anchor, const Piece& p, float gap, bool face_anchor, float lateral) {
    const Placed& a = item(anchor);
    const glm::vec2 f = front_dir(a.yaw);
    const glm::vec2 side(-f.y, f.x);
    const glm::vec2 c = glm::vec2(a.box.center) +
                        f * (a.piece.model->size.y * 0.5f + gap + p.model->size.y * 0.5f) + side * lateral;
    return add(p, face_anchor ? a.yaw + 2 : a.yaw, {c.x, c.y, 0.0f});
}

std::optional<int> Layout::on_top(int support, const Piece& p, Rng& rng, int tries) {
    const Placed s = item(support);
    const glm::vec3 lo = s.box.min(), hi = s.box.max();
    for (int i = 0; i < tries; ++i) {
        const int yaw = s.yaw;
        const Box probe = box_of(p, yaw, {0, 0, 0});
        const glm::vec2 half = glm::vec2(probe.size) * 0.5f;
        // A snug fit (a TV on a shelf its own width) is fine; otherwise keep a few cm from the edge.
        const float margin =
            std::clamp(std::min(hi.x - lo.x - 2 * half.x, hi.y - lo.y - 2 * half.y) * 0.5f, 0.0f, 0.03f);
        if (hi.x - lo.x < 2 * half.x || hi.y - lo.y < 2 * half.y) return std::nullopt;
        // The first try is the centre (a monitor on a desk), later ones anywhere on the top.
        glm::vec2 c = glm::vec2(s.box.center);
        if (i > 0)
            c = {float(rng.uniform(lo.x + half.x + margin, hi.x - half.x - margin)),
                 float(rng.uniform(lo.y + half.y + margin, hi.y - half.y - margin))};
        if (auto id = add(p, yaw, {c.x, c.y, hi.z}, -1, support)) return id;
    }
    return std::nullopt;
}

std::optional<int> Layout::in_corner(const Piece& p, Rng& rng) {
    std::vector<int> corners = {0, 1, 2, 3};
    rng.shuffle(corners);
    for (int c : corners) {
        // Corner c joins wall c and wall c+1: (W,0), (W,D), (0,D), (0,0) for c = 0..3.
        const float half = p.model->size.x * 0.5f + 0.02f;
        const int next = (c + 1) % 4;
        const float t_here = c <= 1 ? room_.wall_length(c) - half : half;
        const float t_next = (next == 2 || next == 3) ? room_.wall_length(next) - half : half;
        if (auto id = against_wall(p, c, t_here)) return id;
        if (auto id = against_wall(p, next, t_next)) return id;
    }
    return std::nullopt;
}

std::optional<int> Layout::free_spot(const Piece& p, Rng& rng, float margin, int tries) {
    for (int i = 0; i < tries; ++i) {
        const int yaw = int(rng.below(4));
        const Box probe = box_of(p, yaw, {0, 0, 0});
        const glm::vec2 half = glm::vec2(probe.size) * 0.5f + margin;
        if (room_.width < 2 * half.x || room_.depth < 2 * half.y) continue;
        const glm::vec2 c(float(rng.uniform(half.x, room_.width - half.x)),
                          float(rng.uniform(half.y, room_.depth - half.y)));
        // The margin keeps a walkway: grow the probe box by it while checking.
        Box grown = box_of(p, yaw, {c.x, c.y, 0.0f});
        grown.size += glm::vec3(2 * margin, 2 * margin, 0.0f);
        if (!fits(grown)) continue;
        if (auto id = add(p, yaw, {c.x, c.y, 0.0f})) return id;
    }
    return std::nullopt;
}

std::optional<int> Layout::below_opening(const Opening& o, const Piece& p) {
    if (p.model->size.z > o.z0 - 0.02f || p.model->size.x > (o.t1 - o.t0) + 0.3f) return std::nullopt;
    return against_wall(p, o.wall, (o.t0 + o.t1) * 0.5f);
}

std::vector<int> Layout::around_table(int table, const std::function<Piece()>& next, int max_chairs,
                                      float gap, Rng& rng) {
    const Placed t = item(table);
    std::vector<int> placed;
    // Sides in a fixed order, long sides first, so larger tables fill their long sides.
    struct Side {
        glm::vec2 normal;
        float length;
    };
    const glm::vec2 half = glm::vec2(t.box.size) * 0.5f;
    std::vector<Side> sides = {
        {{0, -1}, t.box.size.x}, {{0, 1}, t.box.size.x}, {{-1, 0}, t.box.size.y}, {{1, 0}, t.box.size.y}};
    std::stable_sort(sides.begin(), sides.end(),
                     [](const Side& a, const Side& b) { return a.length > b.length; });
    if (rng.chance(0.5)) std::swap(sides[0], sides[1]);
    for (const auto& s : sides) {
        if (int(placed.size()) >= max_chairs) break;
        Piece chair = next();
        const float width = chair.model->size.x;
        int n = std::max(1, int((s.length + 0.05f) / (width + 0.2f)));
        n = std::min(n, max_chairs - int(placed.size()));
        const glm::vec2 along(-s.normal.y, s.normal.x);
        const float offset = std::abs(s.normal.x) > 0 ? half.x : half.y;
        for (int i = 0; i < n; ++i) {
            if (i > 0) chair = next();
            const float u = (float(i) + 0.5f) / float(n) - 0.5f;
            const glm::vec2 c = glm::vec2(t.box.center) +
                                s.normal * (offset + gap + chair.model->size.y * 0.5f) +
                                along * (u * s.length);
            if (auto id = add(chair, yaw_facing(-s.normal), {c.x, c.y, 0.0f})) placed.push_back(*id);
        }
    }
    return placed;
}

} // namespace sg::synth
