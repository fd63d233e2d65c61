#pragma once
// The room as boxes: walls with openings, placed pieces, keep-out zones, and the placement moves the
// room plans are written in (against a wall, beside, in front of, on top of, around a table).
// Every move checks its box against everything already there, so no two pieces interpenetrate.
#include "scene/box.h"
#include "synth/rng.h"
#include "synth/surface.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sg::synth {

// Walls: 0 south (y = 0), 1 east (x = width), 2 north (y = depth), 3 west (x = 0). Along a wall the
// coordinate t is x for walls 0 and 2 and y for walls 1 and 3.
struct Opening {
    std::string label; // "door" or "window"
    int wall = 0;
    float t0 = 0, t1 = 0, z0 = 0, z1 = 0;
};

struct Room {
    std::string type;
    float width = 4, depth = 4, height = 2.6f;
    std::vector<Opening> openings;
    [[nodiscard]] float wall_length(int wall) const { return wall % 2 == 0 ? width : depth; }
};

// What to place: a model and what the scene files say about it.
struct Piece {
    std::string label;
    std::string model_name; // catalog name, or "procedural <what>"
    std::string catalog_id;
    std::string library; // library key, or "procedural"
    std::string creator;
    std::string license;
    std::shared_ptr<const Model> model;
    std::vector<std::optional<glm::vec3>> tint;
    std::string tint_name;  // empty when untinted
    float elevation = 0.0f; // metres above the floor where it hangs (towel, upper cabinet), from the catalog
};

struct Placed {
    int id = -1;
    Piece piece;
    int yaw = 0;
    glm::vec3 origin{0.0f};
    Box box;
    int wall = -1;    // the wall it stands against
    int support = -1; // id of the piece it rests on
    [[nodiscard]] Instance instance() const { return Instance{piece.model, yaw, origin, piece.tint}; }
};

glm::vec2 front_dir(int yaw);    // the way a piece with this yaw faces
glm::vec2 wall_inward(int wall); // into the room
int yaw_facing(glm::vec2 dir);   // quarter-turn yaw whose front is closest to dir

// Interiors overlap by more than eps on every axis (touching is fine: a lamp on a nightstand).
bool boxes_overlap(const Box& a, const Box& b, float eps = 0.002f);

class Layout {
  public:
    explicit Layout(Room room) : room_(std::move(room)) {}
    [[nodiscard]] const Room& room() const { return room_; }
    [[nodiscard]] const std::vector<Placed>& items() const { return items_; }
    [[nodiscard]] const Placed& item(int id) const { return items_[size_t(id)]; }

    [[nodiscard]] static Box box_of(const Piece& p, int yaw, const glm::vec3& origin);
    [[nodiscard]] bool fits(const Box& b) const;
    void keep_out(const Box& b) { keep_out_.push_back(b); }
    // Drops every piece placed after the first n, to undo a group that came out incomplete.
    void truncate(size_t n) {
        if (n < items_.size()) items_.resize(n);
    }

    std::optional<int> add(const Piece& p, int yaw, const glm::vec3& origin, int wall = -1, int support = -1);
    // Back against the wall, facing into the room, centred at t along it.
    std::optional<int> against_wall(const Piece& p, int wall, float t,
                                    std::optional<float> z0 = std::nullopt);
    std::optional<int> along_walls(const Piece& p, Rng& rng, std::vector<int> walls = {}, int tries = 80);
    // Next to an anchor on its left (side -1) or right (+1) as seen facing the anchor, backs aligned.
    std::optional<int> beside(int anchor, const Piece& p, int side, float gap);
    // In front of an anchor; facing it (a chair at a desk) or facing the same way.
    std::optional<int> in_front(int anchor, const Piece& p, float gap, bool face_anchor,
                                float lateral = 0.0f);
    // Left (-1) or right (+1) of an anchor as seen facing it, turned to face the anchor (armchairs at a
    // coffee table).
    std::optional<int> flank(int anchor, const Piece& p, int side, float gap);
    std::optional<int> on_top(int support, const Piece& p, Rng& rng, int tries = 30);
    std::optional<int> in_corner(const Piece& p, Rng& rng);
    std::optional<int> free_spot(const Piece& p, Rng& rng, float margin, int tries = 120);
    // Centred under (below) an opening against its wall, e.g. a radiator under a window.
    std::optional<int> below_opening(const Opening& o, const Piece& p);
    // Chairs on the sides of a table, each facing it; `next` supplies the piece for each chair.
    std::vector<int> around_table(int table, const std::function<Piece()>& next, int max_chairs, float gap,
                                  Rng& rng);

  private:
    Room room_;
    std::vector<Placed> items_;
    std::vector<Box> keep_out_;
};

} // namespace sg::synth
