#pragma once
// Rooms whose bounding box is not the room, for the view tests: an L-shaped room (the bounding box's
// far corner quadrant is outside, behind two walls) and a long hall with five doors.
#include "scene/procedural.h"

namespace sg::test {

// Walls as thin solid boxes, sampled as points (and a mesh) like a scan.
inline void add_wall(SceneBuilder& b, glm::vec2 from, glm::vec2 to, float height = 3.0f) {
    const glm::vec2 lo = glm::min(from, to), hi = glm::max(from, to);
    const glm::vec3 size(std::max(hi.x - lo.x, 0.1f), std::max(hi.y - lo.y, 0.1f), height);
    b.add_box(-1, Box{{0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 0.5f * height}, size},
              Rgb8(215, 210, 200));
}

inline void add_piece(SceneBuilder& b, int id, const std::string& label, glm::vec3 centre, glm::vec3 size,
                      Rgb8 colour) {
    b.add_object(id, label); // first: its parts' points are indexed as they are added
    b.add_box(id, Box{centre, size}, colour);
}

// The 8 x 6 m rectangle [0, 8] x [0, 6] without [5, 8] x [2, 6]: the bounding box's corner (8, 6) and the
// middle of its right edge, (8, 3), lie outside the room, behind the walls x = 5 and y = 2. Furniture in
// both arms. Walls 3 m high, as a scan's reach up to the ceiling: the ceiling cut (top - 0.3 m) leaves
// them above a 2.5 m eye.
inline Scene l_shaped_room(bool with_mesh = false) {
    SceneBuilder b(1500.0f, 11);
    b.add_box(-2, Box{{4.0f, 1.0f, -0.05f}, {8.0f, 2.0f, 0.1f}}, Rgb8(150, 130, 110)); // floor, lower arm
    b.add_box(-2, Box{{2.5f, 4.0f, -0.05f}, {5.0f, 4.0f, 0.1f}}, Rgb8(150, 130, 110)); // floor, upper arm
    add_wall(b, {0.0f, 0.0f}, {8.0f, 0.0f});
    add_wall(b, {8.0f, 0.0f}, {8.0f, 2.0f});
    add_wall(b, {8.0f, 2.0f}, {5.0f, 2.0f});
    add_wall(b, {5.0f, 2.0f}, {5.0f, 6.0f});
    add_wall(b, {5.0f, 6.0f}, {0.0f, 6.0f});
    add_wall(b, {0.0f, 6.0f}, {0.0f, 0.0f});
    add_piece(b, 1, "bed", {1.2f, 4.6f, 0.3f}, {1.6f, 2.0f, 0.6f}, Rgb8(60, 90, 160));
    add_piece(b, 2, "nightstand", {2.5f, 5.5f, 0.3f}, {0.4f, 0.4f, 0.6f}, Rgb8(120, 80, 40));
    add_piece(b, 3, "table", {3.2f, 3.2f, 0.4f}, {1.2f, 0.8f, 0.8f}, Rgb8(140, 100, 60));
    add_piece(b, 4, "chair", {3.2f, 2.5f, 0.45f}, {0.45f, 0.45f, 0.9f}, Rgb8(200, 60, 50));
    add_piece(b, 5, "chair", {6.5f, 1.0f, 0.45f}, {0.45f, 0.45f, 0.9f}, Rgb8(200, 60, 50));
    add_piece(b, 6, "cabinet", {0.3f, 1.0f, 0.9f}, {0.5f, 1.0f, 1.8f}, Rgb8(90, 140, 90));
    add_piece(b, 7, "lamp", {7.6f, 1.6f, 0.8f}, {0.3f, 0.3f, 1.6f}, Rgb8(240, 220, 90));
    add_piece(b, 8, "box", {2.0f, 1.0f, 0.2f}, {0.4f, 0.4f, 0.4f}, Rgb8(180, 150, 120));
    return b.build("l_shaped_room", with_mesh);
}

// A 12 x 4 m hall with five doors along its walls and one chair, beside the fourth door.
inline Scene hall_with_five_doors() {
    SceneBuilder b(300.0f, 5);
    b.add_box(-2, Box{{6.0f, 2.0f, -0.05f}, {12.0f, 4.0f, 0.1f}}, Rgb8(150, 130, 110));
    add_wall(b, {0.0f, 0.0f}, {12.0f, 0.0f});
    add_wall(b, {12.0f, 0.0f}, {12.0f, 4.0f});
    add_wall(b, {12.0f, 4.0f}, {0.0f, 4.0f});
    add_wall(b, {0.0f, 4.0f}, {0.0f, 0.0f});
    const float xs[5] = {1.0f, 3.5f, 6.0f, 10.5f, 8.0f};
    for (int i = 0; i < 5; ++i) {
        const bool north = i % 2 == 0;
        add_piece(b, 10 + i, "door", {xs[i], north ? 3.9f : 0.1f, 1.0f}, {0.9f, 0.12f, 2.0f},
                  Rgb8(130, 90, 60));
    }
    add_piece(b, 20, "chair", {10.5f, 0.8f, 0.45f}, {0.45f, 0.45f, 0.9f}, Rgb8(200, 60, 50));
    add_piece(b, 21, "table", {3.0f, 2.0f, 0.4f}, {1.2f, 0.8f, 0.8f}, Rgb8(140, 100, 60));
    return b.build("hall_with_five_doors", false);
}

} // namespace sg::test
