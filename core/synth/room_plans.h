#pragma once
// Room types and how each is furnished: the functional groups (bed + nightstands + lamps, sofa +
// coffee table + TV, desk + chair + monitor, table + chairs) and what stands along the walls.
#include "synth/piece_source.h"

namespace sg::synth {

// Size and openings of a room of that type; throws sg::Error for an unknown type.
Room make_room(const std::string& type, Rng& rng);

// Places the pieces of the room's type; returns how many pieces it placed.
int furnish(Layout& layout, PieceSource& src, Rng& rng);

} // namespace sg::synth
