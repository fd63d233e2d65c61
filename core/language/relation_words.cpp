// Finding relation phrases in a token stream, with the few context rules a table cannot express
// ("right next to" is not a side, "its back to the wall" is not the back of the room).
#include "language/relation_words.h"

#include "language/relation_patterns.h"

#include <set>

namespace sg {

namespace {
// "right next to", "right above": "right" only intensifies, unless something marks it as a side.
bool is_intensifying_right(const std::vector<Token>& t, size_t i) {
    static const std::set<std::string> kFollow = {
        "next",   "by",      "beside",  "above", "below", "under",   "in",     "on",         "behind",
        "across", "near",    "against", "at",    "there", "here",    "up",     "underneath", "beneath",
        "over",   "between", "infront", "along", "into",  "outside", "inside", "where"};
    static const std::set<std::string> kSide = {"the",   "to",    "your",  "its", "their",  "far",
                                                "most",  "upper", "lower", "top", "bottom", "on",
                                                "front", "back",  "his",   "her"};
    if (i + 1 >= t.size() || !kFollow.count(t[i + 1].text)) return false;
    return i == 0 || !kSide.count(t[i - 1].text);
}
// "the back corner", "in the back": the far side; "its back to the wall", "back to back", "the back of
// the chair" are about an object's own back and say nothing about where it is.
bool is_back_of_room(const std::vector<Token>& t, size_t i) {
    static const std::set<std::string> kBefore = {"the", "in", "at", "towards", "toward", "very", "far"};
    static const std::set<std::string> kOwner = {"its", "his", "her", "your", "their", "my"};
    const std::string prev = i > 0 ? t[i - 1].text : "";
    const std::string next = i + 1 < t.size() ? t[i + 1].text : "";
    if (kOwner.count(prev) || next == "to" || prev == "to") return false;
    if (next == "of") return i >= 2 && (t[i - 2].text == "in" || t[i - 2].text == "at"); // "at the back of"
    return kBefore.count(prev) > 0;
}
// "with its back to the wall" says where the object stands; "with your back to the door" is where the
// viewer stands, which the viewpoint parser reads.
bool is_own_back_to(const std::vector<Token>& t, size_t i) {
    if (i == 0) return false;
    const std::string& prev = t[i - 1].text;
    return prev == "its" || prev == "their" || (prev == "s" && i >= 2 && t[i - 2].text == "it"); // "it 's"
}
} // namespace

int ordinal_value(const std::string& w) {
    static const std::pair<const char*, int> kOrd[] = {
        {"first", 1}, {"second", 2}, {"third", 3}, {"fourth", 4}, {"fifth", 5}, {"sixth", 6}, {"1st", 1},
        {"2nd", 2},   {"3rd", 3},    {"4th", 4},   {"5th", 5},    {"6th", 6},   {"last", 1}};
    for (const auto& [s, v] : kOrd)
        if (w == s) return v;
    return 0;
}

bool is_negation_word(const std::string& w) {
    return w == "not" || w == "no" || w == "without" || w == "never" || w == "neither" || w == "except" ||
           w == "nor";
}

std::vector<Trigger> find_triggers(const std::vector<Token>& tokens, const std::vector<bool>& in_mention) {
    const auto& patterns = relation_patterns();
    std::vector<Trigger> out;
    for (size_t i = 0; i < tokens.size();) {
        const RelationPattern* best = nullptr;
        for (const auto& p : patterns) {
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
        out.push_back(
            {i, i + best->words.size(), best->kind, best->arity, best->strength, best->superlative});
        i += best->words.size();
    }
    return out;
}

} // namespace sg
