// One row per relation kind. The phrases are the words people use in Nr3D / ScanRefer style
// descriptions; the parser prefers the longest phrase that matches ("to the left of" over "left").
#include "language/relation_spec.h"

#include <array>

namespace sg {

namespace {
using K = RelationKind;
using F = RelationFamily;
using P = PickRule;
constexpr Arity B = Arity::Binary;
constexpr Arity U = Arity::Unary;

constexpr RelationPhrase kNear[] = {
    {"next to", B, 1},
    {"right next to", B, 1},
    {"directly next to", B, 1},
    {"immediately next to", B, 1},
    {"next", B, 0.8f},
    {"close to", B, 1},
    {"near", B, 1},
    {"near to", B, 1},
    {"nearby", B, 1},
    {"by", B, 1},
    {"right by", B, 1},
    {"beside", B, 1},
    {"besides", B, 1},
    {"adjacent to", B, 1},
    {"alongside", B, 1},
    {"touching", B, 1},
    {"against", B, 1},
    {"back to", B, 1},
    {"back is to", B, 1},
    {"at", B, 0.6f},
    {"around", B, 0.7f},
    {"surrounding", B, 0.7f},
    {"surrounded by", B, 0.7f},
    {"close by", B, 1},
    {"to the side of", B, 1},
    {"on the side of", B, 0.8f},
    {"with", B, 0.4f},
    {"has", B, 0.4f},
    {"have", B, 0.4f},
    {"holding", B, 0.4f},
    {"containing", B, 0.4f},
    {"attached to", B, 1},
    {"mounted to", B, 1},
    {"fixed to", B, 1},
    {"connected to", B, 0.8f},
    {"covering", B, 0.8f},
    {"covers", B, 0.8f},
    {"diagonal to", B, 0.6f},
    {"diagonal from", B, 0.6f},
    {"diagonally from", B, 0.6f},
    {"diagonally across from", B, 0.6f},
};
constexpr RelationPhrase kClosest[] = {
    {"closest to", B, 1},
    {"closest", B, 1},
    {"nearest to", B, 1},
    {"nearest", B, 1},
    {"closer to", B, 1},
    {"closer", B, 1},
    {"nearer to", B, 1},
    {"nearer", B, 1},
    {"most close to", B, 1},
    {"closes to", B, 1},
    {"closet to", B, 1},
    {"closest in proximity to", B, 1},
    {"closer in proximity to", B, 1},
};
constexpr RelationPhrase kFarthest[] = {
    {"farthest from", B, 1},
    {"furthest from", B, 1},
    {"farther from", B, 1},
    {"further from", B, 1},
    {"farthest", B, 1},
    {"furthest", B, 1},
    {"farther", B, 1},
    {"further", B, 1},
    {"far from", B, 1},
    {"far away from", B, 1},
    {"farthest away from", B, 1},
    {"furthest away from", B, 1},
    {"farther away from", B, 1},
    {"further away from", B, 1},
    {"away from", B, 1},
    {"most far from", B, 1},
    {"far", U, 0.8f},
};
constexpr RelationPhrase kOpposite[] = {
    {"across from", B, 1},
    {"across", B, 1},
    {"opposite", B, 1},
    {"opposite of", B, 1},
    {"opposite to", B, 1},
    {"opposite from", B, 1},
    {"on the other side of", B, 1},
    {"on the opposite side of", B, 1},
    {"other side of", B, 1},
};
constexpr RelationPhrase kLeft[] = {
    {"left", U, 1},
    {"leftmost", U, 1},
    {"left most", U, 1},
    {"far left", U, 1},
    {"furthest left", U, 1},
    {"farthest left", U, 1},
    {"most left", U, 1},
    {"on the left", U, 1},
    {"to the left", U, 1},
    {"on your left", U, 1},
    {"to your left", U, 1},
    {"far left of", B, 1},
    {"to the far left of", B, 1},
    {"on the far left of", B, 1},
    {"far left side of", B, 1},
    {"to the left hand side of", B, 1},
    {"on the left hand side of", B, 1},
    {"left hand side", U, 1},
    {"left of", B, 1},
    {"to the left of", B, 1},
    {"on the left of", B, 1},
    {"on the left side of", B, 1},
    {"to the left side of", B, 1},
    {"left side of", B, 1},
    {"left hand side of", B, 1},
};
constexpr RelationPhrase kRight[] = {
    {"on the right", U, 1},
    {"to the right", U, 1},
    {"on your right", U, 1},
    {"to your right", U, 1},
    {"far right of", B, 1},
    {"to the far right of", B, 1},
    {"on the far right of", B, 1},
    {"far right side of", B, 1},
    {"to the right hand side of", B, 1},
    {"on the right hand side of", B, 1},
    {"right hand side", U, 1},
    {"right", U, 1},
    {"rightmost", U, 1},
    {"right most", U, 1},
    {"far right", U, 1},
    {"furthest right", U, 1},
    {"farthest right", U, 1},
    {"most right", U, 1},
    {"right of", B, 1},
    {"to the right of", B, 1},
    {"on the right of", B, 1},
    {"on the right side of", B, 1},
    {"to the right side of", B, 1},
    {"right side of", B, 1},
    {"right hand side of", B, 1},
};
constexpr RelationPhrase kFront[] = {
    {"in front of", B, 1},     {"front of", B, 1},        {"infront of", B, 1},
    {"in the front of", B, 1}, {"at the front of", B, 1}, {"in front", U, 1},
    {"infront", U, 1},         {"front", U, 1},           {"frontmost", U, 1},
};
constexpr RelationPhrase kBehind[] = {
    {"behind", B, 1},  {"in back of", B, 1}, {"at the back of", B, 0.8f}, {"in the back", U, 1},
    {"back", U, 0.7f}, {"rear", U, 0.8f},    {"in the rear", U, 1},       {"backmost", U, 1},
};
constexpr RelationPhrase kOn[] = {
    {"on", B, 1},         {"on top of", B, 1},  {"top of", B, 1},        {"atop", B, 1},
    {"onto", B, 1},       {"upon", B, 1},       {"on the top of", B, 1}, {"resting on", B, 1},
    {"sitting on", B, 1}, {"sits on", B, 1},    {"placed on", B, 1},     {"lying on", B, 1},
    {"laying on", B, 1},  {"stacked on", B, 1},
};
constexpr RelationPhrase kAbove[] = {
    {"above", B, 1}, {"over", B, 1}, {"higher than", B, 1}, {"directly above", B, 1}, {"right above", B, 1},
};
constexpr RelationPhrase kUnder[] = {
    {"under", B, 1},          {"underneath", B, 1},    {"below", B, 1},        {"beneath", B, 1},
    {"lower than", B, 1},     {"underneath of", B, 1}, {"tucked under", B, 1}, {"tucked into", B, 0.8f},
    {"pushed into", B, 0.8f}, {"pushed under", B, 1},  {"right under", B, 1},
};
constexpr RelationPhrase kInside[] = {
    {"in", B, 0.6f},         {"inside", B, 1},           {"inside of", B, 1},
    {"within", B, 1},        {"outside of", B, 1, true}, // not inside: negated
    {"outside", B, 1, true}, {"into", B, 0.6f},
};
constexpr RelationPhrase kBetween[] = {
    {"between", B, 1},
    {"in between", B, 1},
    {"inbetween", B, 1},
    {"sandwiched between", B, 1},
};
constexpr RelationPhrase kFacing[] = {
    {"facing", B, 1},        {"faces", B, 1},      {"facing towards", B, 1},
    {"facing toward", B, 1}, {"pointed at", B, 1}, {"turned towards", B, 1},
};
constexpr RelationPhrase kLargest[] = {
    {"largest", U, 1},  {"biggest", U, 1},  {"bigger", U, 1},  {"larger", U, 1},
    {"big", U, 0.6f},   {"large", U, 0.6f}, {"huge", U, 0.6f}, {"giant", U, 0.6f},
    {"wider", U, 0.8f}, {"widest", U, 1},   {"wide", U, 0.5f},
};
constexpr RelationPhrase kSmallest[] = {
    {"smallest", U, 1}, {"smaller", U, 1}, {"small", U, 0.6f},  {"little", U, 0.6f},
    {"tiny", U, 0.6f},  {"mini", U, 0.5f}, {"narrow", U, 0.5f}, {"narrower", U, 0.8f},
};
constexpr RelationPhrase kTallest[] = {
    {"tallest", U, 1},
    {"taller", U, 1},
    {"tall", U, 0.6f},
};
constexpr RelationPhrase kShortest[] = {
    {"shortest", U, 1},
    {"shorter", U, 1},
    {"short", U, 0.6f},
};
constexpr RelationPhrase kLongest[] = {
    {"longest", U, 1},
    {"longer", U, 1},
    {"long", U, 0.5f},
};
constexpr RelationPhrase kHighest[] = {
    {"highest", U, 1},   {"top", U, 0.8f},  {"upper", U, 0.8f}, {"overhead", U, 0.8f},
    {"uppermost", U, 1}, {"topmost", U, 1}, {"higher", U, 1},   {"on top", U, 0.8f},
};
constexpr RelationPhrase kLowest[] = {
    {"lowest", U, 1},
    {"bottom", U, 0.8f},
    {"lower", U, 0.8f},
    {"bottommost", U, 1},
};
constexpr RelationPhrase kCorner[] = {
    {"corner", U, 1},
};
constexpr RelationPhrase kMiddle[] = {
    {"middle", U, 1},
    {"center", U, 1},
    {"centre", U, 1},
    {"central", U, 1},
};

constexpr RelationPhrase kAlong[] = {
    {"along", B, 0.8f}, // "along the wall" is a place (near_wall), made by the binder from the room word
};

// RoomCenter and NearWall have no phrase of their own: the binder makes them from room words
// ("in the middle of the room", "against the wall").
// kind, name, family, pick, meaning without an anchor, phrases
constexpr std::array<RelationSpec, kRelationKindCount> kSpecs{{
    {K::Near, "near", F::Distance, P::Never, std::nullopt, kNear},
    {K::Closest, "closest", F::Distance, P::Always, K::Front, kClosest},
    {K::Farthest, "farthest", F::Distance, P::Always, K::Behind, kFarthest},
    {K::Opposite, "opposite", F::Distance, P::Never, std::nullopt, kOpposite},
    {K::Left, "left", F::View, P::WithoutAnchor, K::Left, kLeft},
    {K::Right, "right", F::View, P::WithoutAnchor, K::Right, kRight},
    {K::Front, "front", F::View, P::WithoutAnchor, K::Front, kFront},
    {K::Behind, "behind", F::View, P::WithoutAnchor, K::Behind, kBehind},
    {K::On, "on", F::Contact, P::Never, std::nullopt, kOn},
    {K::Above, "above", F::Contact, P::Never, std::nullopt, kAbove},
    {K::Under, "under", F::Contact, P::Never, std::nullopt, kUnder},
    {K::Inside, "inside", F::Contact, P::Never, std::nullopt, kInside},
    {K::Between, "between", F::Contact, P::Never, std::nullopt, kBetween},
    {K::Facing, "facing", F::Contact, P::Never, std::nullopt, kFacing},
    {K::Largest, "largest", F::Superlative, P::Always, K::Largest, kLargest},
    {K::Smallest, "smallest", F::Superlative, P::Always, K::Smallest, kSmallest},
    {K::Tallest, "tallest", F::Superlative, P::Always, K::Tallest, kTallest},
    {K::Shortest, "shortest", F::Superlative, P::Always, K::Shortest, kShortest},
    {K::Longest, "longest", F::Superlative, P::Always, K::Longest, kLongest},
    {K::Highest, "highest", F::Superlative, P::Always, K::Highest, kHighest},
    {K::Lowest, "lowest", F::Superlative, P::Always, K::Lowest, kLowest},
    {K::Corner, "corner", F::Place, P::Never, K::Corner, kCorner},
    {K::RoomCenter, "room_center", F::Place, P::Never, K::RoomCenter, {}},
    {K::Middle, "middle", F::Place, P::WithoutAnchor, K::Middle, kMiddle},
    {K::NearWall, "near_wall", F::Place, P::Never, K::NearWall, {}},
    {K::Along, "along", F::Distance, P::Never, std::nullopt, kAlong},
}};

// A kind added to SG_RELATION_KINDS without its row (or with rows out of order) does not compile.
constexpr bool rows_complete() {
    for (size_t i = 0; i < kSpecs.size(); ++i)
        if (kSpecs[i].kind != RelationKind(i) || kSpecs[i].name == nullptr || kSpecs[i].name[0] == 0)
            return false;
    return true;
}
static_assert(rows_complete(), "every RelationKind needs its row in kSpecs, in enum order");

} // namespace

std::span<const RelationSpec> relation_specs() {
    return kSpecs;
}

const RelationSpec& relation_spec(RelationKind kind) {
    return kSpecs[size_t(kind)];
}

std::string to_string(RelationKind kind) {
    return relation_spec(kind).name;
}

std::optional<RelationKind> relation_kind_from_string(const std::string& name) {
    for (const auto& s : kSpecs)
        if (name == s.name) return s.kind;
    return std::nullopt;
}

} // namespace sg
