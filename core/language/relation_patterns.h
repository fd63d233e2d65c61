#pragma once
// The table of relation phrases ("next to", "on the left of", "biggest") and what each means.
// Internal to core/language: find_triggers() in relation_words.h is the interface.
#include "language/query_structure.h"
#include "language/relation_words.h"

#include <string>
#include <vector>

namespace sg {

struct RelationPattern {
    std::vector<std::string> words;
    RelationKind kind;
    Arity arity;
    float strength; // 1 for explicit relations, less for adjectives ("big") and weak words ("with")
    bool superlative;
};

// Every pattern, built once.
const std::vector<RelationPattern>& relation_patterns();

} // namespace sg
