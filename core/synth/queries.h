#pragma once
// Referring expressions generated from the scene geometry, each unambiguous by construction: the
// relation is evaluated for every object of the target's class and a query is kept only when the
// target wins by a clear margin (e.g. the closest is at least 25% closer than the runner-up).
#include "scene/box.h"
#include "synth/rng.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sg::synth {

struct QueryObject {
    int id = -1;
    std::string label;
    Box box;
    int yaw = 0;           // quarter turns; meaningful when has_front
    int support = -1;      // id of the object it rests on
    std::string color;     // dominant colour name
    float color_share = 0; // fraction of its surface with that colour
};

struct QueryCandidate {
    std::string type; // unique, color, closest, farthest, left_right, front, behind, view_front,
                      // view_behind, on, under, above, below, between, largest, smallest, tallest,
                      // shortest, ordinal
    int target = -1;
    std::string utterance;
};

// Margins the checks use; public so the tests state them.
struct QueryMargins {
    float closer_ratio = 0.75f;    // closest: d1 <= ratio * d2 (25% closer)
    float min_distance_gap = 0.3f; // metres between the winner and the runner-up
    float lateral_gap = 0.4f;      // left/right: metres between the extreme and the next
    float size_ratio = 1.25f;      // largest/smallest volume ratio
    float height_gap = 0.1f;       // tallest/shortest, metres
};

bool has_front(const std::string& label);
// Things people stand in front of and face when they say "facing the ...".
bool facing_anchor(const std::string& label);
// A landmark: a unique-class object big enough to locate others by ("the cup" is not one).
bool landmark(const QueryObject& o, const std::vector<QueryObject>& all);
std::string plural(const std::string& label);

// Every verified query of the scene, in a fixed order.
std::vector<QueryCandidate> all_query_candidates(const std::vector<QueryObject>& objects,
                                                 const QueryMargins& m = {});

// "facing the window, the chair behind the table": front / behind as seen by a viewer facing a
// landmark, relative to a second one. Appends to out (part of all_query_candidates).
void viewpoint_candidates(const std::vector<QueryObject>& objects, const QueryMargins& m,
                          std::vector<QueryCandidate>& out);

// Up to `count` queries spread over the types, as JSON Lines records of core/eval/query.h.
std::vector<nlohmann::ordered_json>
generate_queries(const std::string& scene_id, const std::vector<QueryObject>& objects, int count, Rng& rng);

// The Nr3D/referit3d token rule: front, behind, back, right, left, facing, leftmost, rightmost,
// looking, across.
bool view_dependent(const std::string& utterance);

} // namespace sg::synth
