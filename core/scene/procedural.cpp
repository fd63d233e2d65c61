#include "scene/procedural.h"

#include <algorithm>
#include <cmath>

namespace sg {

SceneBuilder::SceneBuilder(float points_per_m2, unsigned seed)
    : density_(points_per_m2), rng_(seed * 2654435761ull + 1) {}

float SceneBuilder::uniform() {
    // splitmix64: deterministic on every platform, unlike std::uniform_real_distribution.
    uint64_t z = (rng_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return float((z ^ (z >> 31)) >> 40) / float(1ull << 24);
}

void SceneBuilder::add_box(int object_id, const Box& box, Rgb8 color) {
    parts_.push_back({object_id, box});
    const glm::vec3 lo = box.min(), s = box.size;
    // Surface samples, each face with its own slight shade so flat colours still show form.
    const struct {
        int axis;
        float at;
        float shade;
    } faces[6] = {{2, lo.z + s.z, 1.0f}, {2, lo.z, 0.7f}, {0, lo.x, 0.85f},
                  {0, lo.x + s.x, 0.9f}, {1, lo.y, 0.8f}, {1, lo.y + s.y, 0.95f}};
    for (const auto& f : faces) {
        const int a = (f.axis + 1) % 3, b = (f.axis + 2) % 3;
        const float area = s[a] * s[b];
        const int n = int(std::ceil(area * density_));
        for (int i = 0; i < n; ++i) {
            glm::vec3 p;
            p[f.axis] = f.at;
            p[a] = lo[a] + uniform() * s[a];
            p[b] = lo[b] + uniform() * s[b];
            const float jitter = 0.92f + 0.08f * uniform();
            if (object_id >= 0) {
                auto it = std::find_if(scene_.objects.begin(), scene_.objects.end(),
                                       [&](const Object& o) { return o.id == object_id; });
                if (it != scene_.objects.end()) it->point_indices.push_back(uint32_t(scene_.points.size()));
            }
            scene_.points.positions.push_back(p);
            scene_.points.colors.push_back(
                Rgb8(glm::min(glm::vec3(color) * f.shade * jitter, glm::vec3(255.0f))));
        }
    }
    // Mesh: 8 corners, 12 triangles.
    const auto base = uint32_t(mesh_.positions.size());
    for (int i = 0; i < 8; ++i) {
        mesh_.positions.push_back(
            {(i & 1) ? lo.x + s.x : lo.x, (i & 2) ? lo.y + s.y : lo.y, (i & 4) ? lo.z + s.z : lo.z});
        mesh_.colors.push_back(color);
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh_.faces.push_back({base + q[0], base + q[1], base + q[2]});
        mesh_.faces.push_back({base + q[0], base + q[2], base + q[3]});
    }
}

void SceneBuilder::add_object(int id, const std::string& label) {
    Object o;
    o.id = id;
    o.label = label;
    scene_.objects.push_back(o);
}

Scene SceneBuilder::build(const std::string& name, bool with_mesh) {
    for (auto& o : scene_.objects) {
        bool first = true;
        for (const auto& [id, box] : parts_) {
            if (id != o.id) continue;
            o.box = first ? box : o.box.united(box);
            first = false;
        }
    }
    scene_.name = name;
    scene_.source = "procedural:" + name;
    if (with_mesh) scene_.mesh = mesh_;
    return scene_;
}

namespace {
void table(SceneBuilder& b, int id, glm::vec3 c, glm::vec2 size, float h, Rgb8 color) {
    b.add_object(id, "table");
    b.add_box(id, Box{{c.x, c.y, h - 0.02f}, {size.x, size.y, 0.04f}}, color);
    for (int i = 0; i < 4; ++i) {
        const float dx = (i & 1 ? 0.5f : -0.5f) * (size.x - 0.08f),
                    dy = (i & 2 ? 0.5f : -0.5f) * (size.y - 0.08f);
        b.add_box(id, Box{{c.x + dx, c.y + dy, (h - 0.04f) / 2}, {0.05f, 0.05f, h - 0.04f}}, color);
    }
}
void chair(SceneBuilder& b, int id, glm::vec2 c, float facing_y, Rgb8 color) {
    b.add_object(id, "chair");
    b.add_box(id, Box{{c.x, c.y, 0.45f}, {0.45f, 0.45f, 0.06f}}, color);
    b.add_box(id, Box{{c.x, c.y - facing_y * 0.2f, 0.7f}, {0.45f, 0.05f, 0.5f}}, color);
    b.add_box(id, Box{{c.x, c.y, 0.21f}, {0.35f, 0.35f, 0.42f}}, Rgb8(glm::vec3(color) * 0.6f));
}
} // namespace

Scene make_procedural_room(const ProceduralRoomOptions& o) {
    SceneBuilder b(o.points_per_m2, o.seed);
    const float W = 5.0f, D = 4.0f, H = 2.6f;
    b.add_box(-1, Box{{0, 0, -0.01f}, {W, D, 0.02f}}, {196, 170, 130});     // floor
    b.add_box(-2, Box{{-W / 2, 0, H / 2}, {0.05f, D, H}}, {210, 214, 220}); // walls
    b.add_box(-2, Box{{W / 2, 0, H / 2}, {0.05f, D, H}}, {210, 214, 220});
    b.add_box(-2, Box{{0, D / 2, H / 2}, {W, 0.05f, H}}, {222, 218, 205});
    b.add_box(-2, Box{{0, -D / 2, H / 2}, {W, 0.05f, H}}, {222, 218, 205});
    if (o.with_ceiling) b.add_box(-3, Box{{0, 0, H}, {W, D, 0.02f}}, {250, 250, 250});
    table(b, 1, {0.0f, 0.0f, 0.0f}, {1.4f, 0.8f}, 0.75f, {120, 80, 45});
    chair(b, 2, {-0.35f, -0.7f}, 1.0f, {200, 40, 40});
    chair(b, 3, {0.35f, -0.7f}, 1.0f, {40, 80, 200});
    chair(b, 4, {0.0f, 0.7f}, -1.0f, {200, 40, 40});
    b.add_object(5, "bed");
    b.add_box(5, Box{{-1.6f, 1.0f, 0.25f}, {1.4f, 1.9f, 0.5f}}, {235, 235, 240});
    b.add_box(5, Box{{-1.6f, 1.9f, 0.55f}, {1.4f, 0.08f, 1.1f}}, {110, 70, 40});
    b.add_object(6, "nightstand");
    b.add_box(6, Box{{-0.6f, 1.7f, 0.3f}, {0.45f, 0.4f, 0.6f}}, {150, 100, 60});
    b.add_object(7, "lamp");
    b.add_box(7, Box{{-0.6f, 1.7f, 0.75f}, {0.2f, 0.2f, 0.3f}}, {250, 220, 90});
    b.add_object(8, "cabinet");
    b.add_box(8, Box{{2.2f, -1.2f, 0.5f}, {0.5f, 1.0f, 1.0f}}, {90, 140, 90});
    b.add_object(9, "plant");
    b.add_box(9, Box{{2.1f, 1.6f, 0.2f}, {0.3f, 0.3f, 0.4f}}, {150, 90, 60});
    b.add_box(9, Box{{2.1f, 1.6f, 0.65f}, {0.45f, 0.45f, 0.5f}}, {50, 150, 60});
    return b.build("procedural_room", o.with_mesh);
}

} // namespace sg
