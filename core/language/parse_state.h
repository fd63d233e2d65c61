#pragma once
// Shared working state of the offline parser's passes (viewpoint, target, relations). Internal to
// core/language; callers use parse_query() in query_parser.h.
#include "language/lexicon.h"
#include "language/mentions.h"
#include "language/query_structure.h"
#include "language/relation_words.h"
#include "language/tokenizer.h"

#include <string>
#include <vector>

namespace sg {

struct ParseState {
    std::vector<Token> tokens;
    std::vector<Mention> mentions;
    std::vector<Trigger> triggers;
    std::vector<int> sentence_of;   // sentence index of every token
    std::vector<bool> in_viewpoint; // tokens of the "when facing the bed" clause
    int viewpoint_mention = -1;     // the object faced (or stood at, when nothing is faced)
    int standing_mention = -1;      // the object stood at, when something else is faced
    Viewpoint viewpoint;
    int target_mention = -1;
    std::string target_reason;
    const std::vector<std::string>* scene_labels = nullptr;

    // Does the mention match any label of the scene?
    [[nodiscard]] bool names_scene_object(const Mention& m) const;

    [[nodiscard]] const std::string& word(size_t i) const {
        static const std::string empty;
        return i < tokens.size() ? tokens[i].text : empty;
    }
    [[nodiscard]] bool same_sentence(size_t a, size_t b) const {
        return a < sentence_of.size() && b < sentence_of.size() && sentence_of[a] == sentence_of[b];
    }
    [[nodiscard]] bool is_object(const Mention& m) const { return !m.structural && !m.pronoun; }
    [[nodiscard]] bool is_viewpoint(int m) const {
        return m >= 0 && (m == viewpoint_mention || m == standing_mention);
    }
    // Index of the mention that starts at token i, or -1.
    [[nodiscard]] int mention_at(size_t i) const {
        for (size_t k = 0; k < mentions.size(); ++k)
            if (mentions[k].begin == i) return int(k);
        return -1;
    }
    [[nodiscard]] int trigger_at(size_t i) const {
        for (size_t k = 0; k < triggers.size(); ++k)
            if (triggers[k].begin <= i && i < triggers[k].end) return int(k);
        return -1;
    }
};

// The first mention starting within max_words tokens of pos, unless a barrier, relation word or
// punctuation comes first; -1 when none.
int anchor_after(const ParseState& state, size_t pos, size_t max_words = 6);

void detect_viewpoint(ParseState& state);
void choose_target(ParseState& state);
void collect_target_attributes(const ParseState& state, TargetPhrase& target);
// The relations of the target, with anchors as phrases; also fills the target's attributes.
std::vector<Relation> bind_relations(ParseState& state, TargetPhrase& target);

} // namespace sg
