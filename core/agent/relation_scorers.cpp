// One row per relation kind. A weight was tuned on the dev split per kind, never per query.
#include "agent/relation_scorers.h"

#include <array>

namespace sg::relation_detail {

namespace {
using K = RelationKind;
using M = AnchorMeasure;

// kind, default weight, with an anchor, its fit, without an anchor
constexpr std::array<RelationScorer, kRelationKindCount> kScorers{{
    {K::Near, 1.33f, M::Gap, nullptr, nullptr},
    {K::Closest, 1.6f, M::Gap, nullptr, nullptr},
    {K::Farthest, 1.2f, M::CentreDistance, nullptr, nullptr},
    {K::Opposite, 0.6f, M::CentreDistance, nullptr, nullptr},
    {K::Left, 0.75f, M::Fit, left_of_fit, leftmost},
    {K::Right, 0.75f, M::Fit, right_of_fit, rightmost},
    {K::Front, 0.8f, M::Fit, in_front_of_fit, frontmost},
    {K::Behind, 0.4f, M::Fit, behind_fit, backmost},
    {K::On, 0.75f, M::Fit, on_fit, nullptr},
    {K::Above, 1.06f, M::Fit, above_fit, nullptr},
    {K::Under, 1.06f, M::Fit, under_fit, nullptr},
    {K::Inside, 0.6f, M::Fit, inside_fit, nullptr},
    {K::Between, 1.0f, M::Between, nullptr, nullptr},
    {K::Facing, 0.5f, M::Gap, nullptr, nullptr},
    {K::Largest, 0.7f, M::None, nullptr, largest},
    {K::Smallest, 0.7f, M::None, nullptr, smallest},
    {K::Tallest, 0.7f, M::None, nullptr, tallest},
    {K::Shortest, 0.7f, M::None, nullptr, shortest},
    {K::Longest, 0.7f, M::None, nullptr, longest},
    {K::Highest, 0.6f, M::None, nullptr, highest},
    {K::Lowest, 1.2f, M::None, nullptr, lowest},
    {K::Corner, 0.93f, M::None, nullptr, in_corner},
    {K::RoomCenter, 0.45f, M::None, nullptr, in_room_centre},
    {K::Middle, 0.7f, M::None, nullptr, in_middle},
    {K::NearWall, 0.5f, M::None, nullptr, against_wall},
    {K::Along, 1.33f, M::Fit, along_fit, nullptr},
}};

// A kind added to SG_RELATION_KINDS without its row, or a row out of order, does not compile. Whether
// each row has the fit or ranking its measure needs is checked by the test "relation scorers: every row
// has the functions its measure calls": comparing an extern function's address with nullptr is not a
// constant expression where null-pointer checks are kept (GCC under -fsanitize).
constexpr bool rows_complete() {
    for (size_t i = 0; i < kScorers.size(); ++i) {
        const RelationScorer& s = kScorers[i];
        if (s.kind != RelationKind(i) || s.weight <= 0.0f) return false;
    }
    return true;
}
static_assert(rows_complete(), "every RelationKind needs its scorer row, in enum order");

} // namespace

std::span<const RelationScorer> relation_scorers() {
    return kScorers;
}

const RelationScorer& relation_scorer(RelationKind kind) {
    return kScorers[size_t(kind)];
}

} // namespace sg::relation_detail
