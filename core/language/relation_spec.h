#pragma once
// What a relation kind means in words, in one row per kind (relation_spec.cpp): its name in JSON and in
// the agent's options, its family, whether it picks one candidate or filters them, what it means
// without an anchor, and the phrases that express it. The enum's names, the JSON mapping, is_pick and
// the parser's phrase table all come from these rows. How the offline agent measures a kind (its
// weight, its geometry) is the kind's row in agent/relation_scorers.cpp, since this module knows no
// boxes; a kind without that row does not compile either.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace sg {

// The kinds, listed once: the enum and its size come from this list.
// clang-format off
#define SG_RELATION_KINDS(X)                                                                   \
    X(Near) X(Closest) X(Farthest) X(Opposite)                                                 \
    X(Left) X(Right) X(Front) X(Behind)                                                        \
    X(On) X(Above) X(Under) X(Inside) X(Between) X(Facing)                                     \
    X(Largest) X(Smallest) X(Tallest) X(Shortest) X(Longest) X(Highest) X(Lowest)              \
    X(Corner) X(RoomCenter) X(Middle) X(NearWall) X(Along)
// clang-format on

#define SG_RELATION_KIND_ENUMERATOR(name) name,
enum class RelationKind { SG_RELATION_KINDS(SG_RELATION_KIND_ENUMERATOR) };
#undef SG_RELATION_KIND_ENUMERATOR
#define SG_RELATION_KIND_COUNT(name) +1
inline constexpr size_t kRelationKindCount = 0 SG_RELATION_KINDS(SG_RELATION_KIND_COUNT);
#undef SG_RELATION_KIND_COUNT

// Binary phrases want an anchor after them ("next to X"); unary ones never take one ("leftmost").
enum class Arity { Unary, Binary };

enum class RelationFamily {
    Distance,    // measured as the gap between boxes: near, closest, farthest, opposite
    View,        // in the viewer's frame: left, right, front, behind
    Contact,     // vertical, containment, between, facing
    Superlative, // size and height over the candidates
    Place,       // places in the room, or among the candidates (middle)
};

// Whether a relation picks one candidate among those still in the running ("the leftmost") or filters
// every candidate ("next to the door"). Negated relations always filter; ordinals always pick.
enum class PickRule { Never, Always, WithoutAnchor };

struct RelationPhrase {
    const char* words;
    Arity arity;
    float strength = 1.0f; // 1 for explicit relations, less for adjectives ("big") and weak words ("with")
    bool negates = false;  // the kind, negated: "outside of the bathroom" is not in it
};

struct RelationSpec {
    RelationKind kind;
    const char* name;
    RelationFamily family;
    PickRule pick;
    // What a phrase of this kind means with no anchor found: "the closest one" is the front one;
    // nullopt drops the relation ("the one next to").
    std::optional<RelationKind> without_anchor;
    std::span<const RelationPhrase> phrases;
};

// Every kind's row, in enum order.
std::span<const RelationSpec> relation_specs();
const RelationSpec& relation_spec(RelationKind kind);

std::string to_string(RelationKind kind);
std::optional<RelationKind> relation_kind_from_string(const std::string& name);

inline bool is_view_kind(RelationKind k) {
    return relation_spec(k).family == RelationFamily::View;
}
// Words that pick among objects by size, height or side: "the big table", "the left bed".
inline bool is_selector_kind(RelationKind k) {
    const RelationFamily f = relation_spec(k).family;
    return f == RelationFamily::Superlative || f == RelationFamily::View;
}

} // namespace sg
