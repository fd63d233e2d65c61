#pragma once
// The words that express relations ("closest to", "on the left of", "underneath", "biggest"),
// found in a token stream longest-first.
#include "language/query_structure.h"
#include "language/tokenizer.h"

#include <vector>

namespace sg {

// Binary triggers want an anchor after them ("next to X"); unary ones never take one ("leftmost").
enum class Arity { Unary, Binary };

struct Trigger {
    size_t begin = 0, end = 0; // token range
    RelationKind kind = RelationKind::Near;
    Arity arity = Arity::Binary;
    float strength = 1.0f;
    bool superlative = false; // "closest", "leftmost": picks one, rather than filters
};

// Tokens inside [blocked_begin[i], blocked_end[i]) ranges (object mentions) are never triggers, so
// "front door" stays a door.
std::vector<Trigger> find_triggers(const std::vector<Token>& tokens, const std::vector<bool>& in_mention);

// 1..6 for first..sixth (and 1st, 2nd...), 1 for "last"; 0 otherwise.
int ordinal_value(const std::string& word);

bool is_negation_word(const std::string& word);

} // namespace sg
