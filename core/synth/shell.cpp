#include "synth/shell.h"

#include <algorithm>
#include <cmath>

namespace sg::synth {

namespace {
// A flat coloured rectangle model from corner a, spanned by u and v (world coordinates).
void add_quad(Model& m, const glm::vec3& a, const glm::vec3& u, const glm::vec3& v, const glm::vec3& color) {
    const int32_t mat = int32_t(m.materials.size());
    m.materials.push_back(Material{"shell", color, 1.0f, nullptr});
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {a, a + u, a + u + v, a + v});
    ObjTriangle t1, t2;
    t1.v = {b, b + 1, b + 2};
    t2.v = {b, b + 2, b + 3};
    t1.material = t2.material = mat;
    m.triangles.push_back(t1);
    m.triangles.push_back(t2);
}

glm::vec3 jitter(const glm::vec3& c, Rng& rng, float amount) {
    return glm::clamp(c * float(1.0 + rng.uniform(-amount, amount)), 0.0f, 1.0f);
}

// Wall w as the rectangle [0, L] x [0, H] in (t, z); world point of (t, z).
glm::vec3 wall_point(const Room& r, int wall, float t, float z) {
    switch (wall) {
    case 0:
        return {t, 0.0f, z};
    case 1:
        return {r.width, t, z};
    case 2:
        return {t, r.depth, z};
    default:
        return {0.0f, t, z};
    }
}

Model door_model(Rng& rng) {
    const bool wood = rng.chance(0.5);
    const glm::vec3 slab = wood ? glm::vec3(0.48f, 0.3f, 0.17f) : glm::vec3(0.9f, 0.9f, 0.88f);
    const glm::vec3 frame = wood ? glm::vec3(0.38f, 0.24f, 0.13f) : glm::vec3(0.82f, 0.82f, 0.8f);
    const glm::vec3 metal(0.6f, 0.6f, 0.62f);
    const float w = 0.9f, h = 2.05f;
    return box_model("door", {{{-w / 2 + 0.05f, -0.015f, 0.0f}, {w / 2 - 0.05f, 0.025f, h - 0.05f}, slab},
                              {{-w / 2, -0.025f, 0.0f}, {-w / 2 + 0.05f, 0.025f, h}, frame},
                              {{w / 2 - 0.05f, -0.025f, 0.0f}, {w / 2, 0.025f, h}, frame},
                              {{-w / 2 + 0.05f, -0.025f, h - 0.05f}, {w / 2 - 0.05f, 0.025f, h}, frame},
                              {{w / 2 - 0.2f, -0.025f, 1.0f}, {w / 2 - 0.08f, -0.015f, 1.04f}, metal}});
}

Model window_model(float w, float h) {
    const glm::vec3 frame(0.93f, 0.93f, 0.92f), glass(0.62f, 0.75f, 0.85f), sill(0.85f, 0.84f, 0.8f);
    const float f = 0.06f;
    return box_model("window", {{{-w / 2, -0.02f, 0.0f}, {w / 2, 0.03f, f}, frame},
                                {{-w / 2, -0.02f, h - f}, {w / 2, 0.03f, h}, frame},
                                {{-w / 2, -0.02f, f}, {-w / 2 + f, 0.03f, h - f}, frame},
                                {{w / 2 - f, -0.02f, f}, {w / 2, 0.03f, h - f}, frame},
                                {{-f / 2, -0.02f, f}, {f / 2, 0.03f, h - f}, frame},
                                {{-w / 2 + f, 0.02f, f}, {w / 2 - f, 0.03f, h - f}, glass},
                                {{-w / 2 - 0.04f, -0.07f, -0.03f}, {w / 2 + 0.04f, 0.03f, 0.0f}, sill}});
}
} // namespace

Piece procedural_piece(const std::string& label, Model model) {
    Piece p;
    p.label = label;
    p.model_name = "procedural " + label;
    p.library = "procedural";
    p.creator = "SeeGround Inspector";
    p.license = "Public domain";
    p.model = std::make_shared<const Model>(std::move(model));
    return p;
}

Model monitor_model(Rng& rng) {
    const float w = float(rng.uniform(0.5, 0.62)), h = w * 0.58f;
    const glm::vec3 body = rng.chance(0.7) ? glm::vec3(0.1f) : glm::vec3(0.82f, 0.82f, 0.84f);
    const glm::vec3 screen(0.05f, 0.07f, 0.1f);
    return box_model("monitor",
                     {{{-0.1f, -0.09f, 0.0f}, {0.1f, 0.09f, 0.015f}, body},
                      {{-0.025f, 0.02f, 0.015f}, {0.025f, 0.05f, 0.12f}, body},
                      {{-w / 2, -0.01f, 0.1f}, {w / 2, 0.02f, 0.1f + h}, body},
                      {{-w / 2 + 0.01f, -0.012f, 0.11f}, {w / 2 - 0.01f, -0.01f, 0.09f + h}, screen}});
}

void add_openings(Room& room, Rng& rng, int windows) {
    auto free_on_wall = [&](int wall, float t0, float t1) {
        for (const auto& o : room.openings)
            if (o.wall == wall && t0 < o.t1 + 0.3f && o.t0 < t1 + 0.3f) return false;
        return true;
    };
    const int door_wall = int(rng.below(4));
    {
        const float len = room.wall_length(door_wall), w = 0.9f;
        const float t = rng.chance(0.5) ? float(rng.uniform(0.25 + w / 2, len - 0.25 - w / 2))
                                        : (rng.chance(0.5) ? 0.3f + w / 2 : len - 0.3f - w / 2);
        room.openings.push_back({"door", door_wall, t - w / 2, t + w / 2, 0.0f, 2.05f});
    }
    for (int i = 0, tries = 0; i < windows && tries < 60; ++tries) {
        int wall = int(rng.below(4));
        if (wall == door_wall && tries < 30) continue;
        const float len = room.wall_length(wall);
        const float w = float(rng.uniform(0.9, std::min(1.6, double(len) * 0.4)));
        const float t = float(rng.uniform(0.4 + w / 2, len - 0.4 - w / 2));
        if (!free_on_wall(wall, t - w / 2, t + w / 2)) continue;
        const float sill = float(rng.uniform(0.85, 0.95));
        room.openings.push_back(
            {"window", wall, t - w / 2, t + w / 2, sill, sill + float(rng.uniform(1.1, 1.25))});
        ++i;
    }
}

void place_openings(Layout& layout, Rng& rng, PieceSource* src) {
    const Room& room = layout.room();
    for (const auto& o : room.openings) {
        const bool door = o.label == "door";
        // Catalog pieces are made to sit in a wall; 12 cm deep they stand just proud of our wall plane.
        const glm::vec3 size_cm = glm::vec3(o.t1 - o.t0, 0.12f, o.z1 - o.z0) * 100.0f;
        std::optional<Piece> p;
        if (src && src->has(opening_key(o.label)))
            p = src->pick(opening_key(o.label), rng, {}, size_cm, o.label);
        if (!p)
            p = procedural_piece(o.label, door ? door_model(rng) : window_model(o.t1 - o.t0, o.z1 - o.z0));
        layout.against_wall(*p, o.wall, (o.t0 + o.t1) * 0.5f, o.z0);
        // Clear space in front: the door's swing, and no tall piece hiding a window.
        const float depth = door ? 1.0f : 0.45f;
        const glm::vec3 a = wall_point(room, o.wall, o.t0 - 0.1f, door ? 0.0f : o.z0 + 0.02f);
        const glm::vec3 b = wall_point(room, o.wall, o.t1 + 0.1f, o.z1);
        const glm::vec3 in = glm::vec3(wall_inward(o.wall), 0.0f) * depth;
        layout.keep_out(Box::from_min_max(glm::min(a, b + in), glm::max(a, b + in)));
    }
}

std::vector<Instance> shell_instances(const Room& room, Rng& rng) {
    Model floor;
    floor.name = "floor";
    const bool tiles = room.type == "bathroom" || room.type == "kitchen";
    if (tiles) {
        const float s = 0.3f;
        const glm::vec3 a = rng.chance(0.5) ? glm::vec3(0.85f, 0.83f, 0.78f) : glm::vec3(0.75f, 0.76f, 0.78f);
        const glm::vec3 b = a * 0.82f;
        for (float y = 0; y < room.depth - 1e-4f; y += s)
            for (float x = 0; x < room.width - 1e-4f; x += s) {
                const bool odd = (int(std::lround(x / s)) + int(std::lround(y / s))) % 2;
                add_quad(floor, {x, y, 0}, {std::min(s, room.width - x), 0, 0},
                         {0, std::min(s, room.depth - y), 0}, jitter(odd ? b : a, rng, 0.03f));
            }
    } else {
        // Wooden planks along x, 1.2 m long, staggered, each a slightly different tone.
        const glm::vec3 wood = rng.pick(
            std::vector<glm::vec3>{{0.62f, 0.45f, 0.3f}, {0.72f, 0.58f, 0.4f}, {0.5f, 0.34f, 0.22f}});
        const float pw = 0.18f, pl = 1.2f;
        int row = 0;
        for (float y = 0; y < room.depth - 1e-4f; y += pw, ++row) {
            float x = 0;
            for (float len = (row % 3) * 0.4f + 0.4f; x < room.width - 1e-4f; x += len, len = pl) {
                const float l = std::min(len, room.width - x);
                add_quad(floor, {x, y, 0}, {l, 0, 0}, {0, std::min(pw, room.depth - y), 0},
                         jitter(wood, rng, 0.1f));
            }
        }
    }
    floor.size = {room.width, room.depth, 0.0f};

    Model walls;
    walls.name = "walls";
    const glm::vec3 paint = rng.pick(std::vector<glm::vec3>{
        {0.92f, 0.91f, 0.88f}, {0.9f, 0.86f, 0.78f}, {0.8f, 0.86f, 0.9f}, {0.86f, 0.9f, 0.82f}});
    for (int w = 0; w < 4; ++w) {
        std::vector<Opening> ops;
        for (const auto& o : room.openings)
            if (o.wall == w) ops.push_back(o);
        std::sort(ops.begin(), ops.end(), [](const Opening& a, const Opening& b) { return a.t0 < b.t0; });
        const float len = room.wall_length(w), h = room.height;
        // Vertical strips: full height between openings, below and above each opening.
        auto strip = [&](float t0, float t1, float z0, float z1) {
            if (t1 - t0 < 1e-4f || z1 - z0 < 1e-4f) return;
            const glm::vec3 a = wall_point(room, w, t0, z0);
            add_quad(walls, a, wall_point(room, w, t1, z0) - a, wall_point(room, w, t0, z1) - a, paint);
        };
        float t = 0;
        for (const auto& o : ops) {
            strip(t, o.t0, 0, h);
            strip(o.t0, o.t1, 0, o.z0);
            strip(o.t0, o.t1, o.z1, h);
            t = o.t1;
        }
        strip(t, len, 0, h);
    }
    walls.size = {room.width, room.depth, room.height};
    return {Instance{std::make_shared<const Model>(std::move(floor)), 0, glm::vec3(0), {}},
            Instance{std::make_shared<const Model>(std::move(walls)), 0, glm::vec3(0), {}}};
}

} // namespace sg::synth
