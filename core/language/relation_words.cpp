// Finding relation phrases in a token stream, with the few context rules a table cannot express
// ("right next to" is not a side, "its back to the wall" is not the back of the room).
#include "language/relation_words.h"

#include "language/lexicon.h"

#include <sstream>
#include <string>

namespace sg {

namespace {
// "right next to", "right above": "right" only intensifies, unless something marks it as a side.
bool is_intensifying_right(const std::vector<Token>& t, size_t i) {
    if (i + 1 >= t.size() || !is_intensified_by_right(t[i + 1].text)) return false;
    return i == 0 || !marks_right_as_side(t[i - 1].text);
}
// "the back corner", "in the back": the far side; "its back to the wall", "back to back", "the back of
// the chair" are about an object's own back and say nothing about where it is.
bool is_back_of_room(const std::vector<Token>& t, size_t i) {
    const std::string prev = i > 0 ? t[i - 1].text : "";
    const std::string next = i + 1 < t.size() ? t[i + 1].text : "";
    if (is_possessive(prev) || next == "to" || prev == "to") return false;
    if (next == "of") return i >= 2 && (t[i - 2].text == "in" || t[i - 2].text == "at"); // "at the back of"
    return marks_back_as_room_side(prev);
}
// "with its back to the wall" says where the object stands; "with your back to the door" is where the
// viewer stands, which the viewpoint parser reads.
bool is_own_back_to(const std::vector<Token>& t, size_t i) {
    if (i == 0) return false;
    const std::string& prev = t[i - 1].text;
    return is_object_possessive(prev) || (is_clitic_s(prev) && i >= 2 && t[i - 2].text == "it"); // "it 's"
}

struct Pattern {
    std::vector<std::string> words;
    RelationKind kind;
    RelationPhrase phrase;
    bool superlative; // unary phrases, and binary ones of kinds that pick ("closest to")
};

// Every spec's phrases, split into words once.
const std::vector<Pattern>& patterns() {
    static const std::vector<Pattern> all = [] {
        std::vector<Pattern> out;
        for (const RelationSpec& spec : relation_specs())
            for (const RelationPhrase& p : spec.phrases) {
                std::istringstream in(p.words);
                std::vector<std::string> words;
                for (std::string w; in >> w;)
                    words.push_back(w);
                out.push_back({std::move(words), spec.kind, p,
                               p.arity == Arity::Unary || spec.pick == PickRule::Always});
            }
        return out;
    }();
    return all;
}
} // namespace

std::vector<Trigger> find_triggers(const std::vector<Token>& tokens, const std::vector<bool>& in_mention) {
    std::vector<Trigger> out;
    for (size_t i = 0; i < tokens.size();) {
        const Pattern* best = nullptr;
        for (const auto& p : patterns()) {
            if (i + p.words.size() > tokens.size() || (best && p.words.size() <= best->words.size()))
                continue;
            bool ok = true;
            for (size_t k = 0; k < p.words.size() && ok; ++k)
                ok = tokens[i + k].text == p.words[k] && !in_mention[i + k];
            if (ok) best = &p;
        }
        if (!best ||
            (best->words[0] == "right" && best->words.size() == 1 && is_intensifying_right(tokens, i)) ||
            (best->words[0] == "back" && best->words.size() == 1 && !is_back_of_room(tokens, i)) ||
            (best->words[0] == "back" && best->words.size() > 1 && best->words.back() == "to" &&
             !is_own_back_to(tokens, i))) {
            ++i;
            continue;
        }
        out.push_back({i, i + best->words.size(), best->kind, best->phrase.arity, best->phrase.strength,
                       best->superlative, best->phrase.negates});
        i += best->words.size();
    }
    return out;
}

} // namespace sg
