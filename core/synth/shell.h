#pragma once
// The room shell: a door and windows cut into four walls, a floor, and the procedural pieces the
// CC-0 catalog lacks (door, window, computer monitor). Floor and walls go into the mesh and the
// points but are not objects, as in ScanNet's object tables.
#include "synth/piece_source.h"

namespace sg::synth {

// Picks a door and `windows` windows on the walls (no two overlapping, none too close to a corner).
void add_openings(Room& room, Rng& rng, int windows);

// Places the door and window pieces in their openings and keeps the space in front of them clear.
// A catalog door or window (from a library that has one) is resized to the opening; without one,
// a procedural door or window in plausible colours stands in.
void place_openings(Layout& layout, Rng& rng, PieceSource* src = nullptr);

// Floor and walls (with holes where the openings are), in world coordinates.
std::vector<Instance> shell_instances(const Room& room, Rng& rng);

Piece procedural_piece(const std::string& label, Model model);
Model monitor_model(Rng& rng);

} // namespace sg::synth
