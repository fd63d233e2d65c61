#pragma once
// The words that express relations ("closest to", "on the left of", "underneath", "biggest"),
// found in a token stream longest-first. The phrases are the RelationSpec rows' (relation_spec.h).
#include "language/relation_spec.h"
#include "language/tokenizer.h"

#include <vector>

namespace sg {

struct Trigger {
    size_t begin = 0, end = 0; // token range
    RelationKind kind = RelationKind::Near;
    Arity arity = Arity::Binary;
    float strength = 1.0f;
    bool superlative = false; // "closest", "leftmost": picks one, rather than filters
    bool negates = false;     // "outside of": the kind, negated
};

// Tokens inside [blocked_begin[i], blocked_end[i]) ranges (object mentions) are never triggers, so
// "front door" stays a door.
std::vector<Trigger> find_triggers(const std::vector<Token>& tokens, const std::vector<bool>& in_mention);

} // namespace sg
