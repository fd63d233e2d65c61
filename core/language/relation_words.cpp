#include "language/relation_words.h"

#include <set>
#include <sstream>

namespace sg {

namespace {
struct Pattern {
    std::vector<std::string> words;
    RelationKind kind;
    Arity arity;
    float strength;
    bool superlative;
};

using K = RelationKind;
constexpr Arity B = Arity::Binary;
constexpr Arity U = Arity::Unary;

std::vector<std::string> split(const char* s) {
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string x; in >> x;)
        w.push_back(x);
    return w;
}

std::vector<Pattern> build_patterns() {
    struct Row {
        const char* text;
        RelationKind kind;
        Arity arity;
        float strength;
        bool superlative;
    };
    static const Row rows[] = {
        // Distance.
        {"next to", K::Near, B, 1, false},
        {"right next to", K::Near, B, 1, false},
        {"directly next to", K::Near, B, 1, false},
        {"immediately next to", K::Near, B, 1, false},
        {"next", K::Near, B, 0.8f, false},
        {"close to", K::Near, B, 1, false},
        {"near", K::Near, B, 1, false},
        {"near to", K::Near, B, 1, false},
        {"nearby", K::Near, B, 1, false},
        {"by", K::Near, B, 1, false},
        {"right by", K::Near, B, 1, false},
        {"beside", K::Near, B, 1, false},
        {"besides", K::Near, B, 1, false},
        {"adjacent to", K::Near, B, 1, false},
        {"alongside", K::Near, B, 1, false},
        {"along", K::Near, B, 0.8f, false},
        {"touching", K::Near, B, 1, false},
        {"against", K::Near, B, 1, false},
        {"at", K::Near, B, 0.6f, false},
        {"around", K::Near, B, 0.7f, false},
        {"surrounding", K::Near, B, 0.7f, false},
        {"surrounded by", K::Near, B, 0.7f, false},
        {"close by", K::Near, B, 1, false},
        {"to the side of", K::Near, B, 1, false},
        {"on the side of", K::Near, B, 0.8f, false},
        {"with", K::Near, B, 0.4f, false},
        {"has", K::Near, B, 0.4f, false},
        {"have", K::Near, B, 0.4f, false},
        {"holding", K::Near, B, 0.4f, false},
        {"containing", K::Near, B, 0.4f, false},
        {"closest to", K::Closest, B, 1, true},
        {"closest", K::Closest, B, 1, true},
        {"nearest to", K::Closest, B, 1, true},
        {"nearest", K::Closest, B, 1, true},
        {"closer to", K::Closest, B, 1, true},
        {"closer", K::Closest, B, 1, true},
        {"nearer to", K::Closest, B, 1, true},
        {"nearer", K::Closest, B, 1, true},
        {"most close to", K::Closest, B, 1, true},
        {"closes to", K::Closest, B, 1, true},
        {"closet to", K::Closest, B, 1, true},
        {"farthest from", K::Farthest, B, 1, true},
        {"furthest from", K::Farthest, B, 1, true},
        {"farther from", K::Farthest, B, 1, true},
        {"further from", K::Farthest, B, 1, true},
        {"farthest", K::Farthest, B, 1, true},
        {"furthest", K::Farthest, B, 1, true},
        {"farther", K::Farthest, B, 1, true},
        {"further", K::Farthest, B, 1, true},
        {"far from", K::Farthest, B, 1, true},
        {"far away from", K::Farthest, B, 1, true},
        {"farthest away from", K::Farthest, B, 1, true}, {"furthest away from", K::Farthest, B, 1, true},
        {"farther away from", K::Farthest, B, 1, true}, {"further away from", K::Farthest, B, 1, true},
        {"closest in proximity to", K::Closest, B, 1, true}, {"closer in proximity to", K::Closest, B, 1, true},
        {"away from", K::Farthest, B, 1, true},
        {"most far from", K::Farthest, B, 1, true},
        {"far", K::Farthest, U, 0.8f, true},
        {"across from", K::Opposite, B, 1, false},
        {"across", K::Opposite, B, 1, false},
        {"opposite", K::Opposite, B, 1, false},
        {"opposite of", K::Opposite, B, 1, false},
        {"opposite to", K::Opposite, B, 1, false},
        {"opposite from", K::Opposite, B, 1, false},
        {"on the other side of", K::Opposite, B, 1, false},
        {"on the opposite side of", K::Opposite, B, 1, false},
        {"other side of", K::Opposite, B, 1, false},
        // View-dependent.
        {"left", K::Left, U, 1, true},
        {"leftmost", K::Left, U, 1, true},
        {"left most", K::Left, U, 1, true},
        {"far left", K::Left, U, 1, true},
        {"furthest left", K::Left, U, 1, true},
        {"farthest left", K::Left, U, 1, true},
        {"most left", K::Left, U, 1, true},
        {"on the left", K::Left, U, 1, true},
        {"to the left", K::Left, U, 1, true},
        {"on your left", K::Left, U, 1, true},
        {"to your left", K::Left, U, 1, true},
        {"on the right", K::Right, U, 1, true},
        {"to the right", K::Right, U, 1, true},
        {"on your right", K::Right, U, 1, true},
        {"to your right", K::Right, U, 1, true},
        {"to the far left of", K::Left, B, 1, false},
        {"on the far left of", K::Left, B, 1, false},
        {"far left side of", K::Left, B, 1, false},
        {"to the left hand side of", K::Left, B, 1, false},
        {"on the left hand side of", K::Left, B, 1, false},
        {"left hand side", K::Left, U, 1, true},
        {"to the far right of", K::Right, B, 1, false},
        {"on the far right of", K::Right, B, 1, false},
        {"far right side of", K::Right, B, 1, false},
        {"to the right hand side of", K::Right, B, 1, false},
        {"on the right hand side of", K::Right, B, 1, false},
        {"right hand side", K::Right, U, 1, true},
        {"left of", K::Left, B, 1, false},
        {"to the left of", K::Left, B, 1, false},
        {"on the left of", K::Left, B, 1, false},
        {"on the left side of", K::Left, B, 1, false},
        {"to the left side of", K::Left, B, 1, false},
        {"left side of", K::Left, B, 1, false},
        {"left hand side of", K::Left, B, 1, false},
        {"right", K::Right, U, 1, true},
        {"rightmost", K::Right, U, 1, true},
        {"right most", K::Right, U, 1, true},
        {"far right", K::Right, U, 1, true},
        {"furthest right", K::Right, U, 1, true},
        {"farthest right", K::Right, U, 1, true},
        {"most right", K::Right, U, 1, true},
        {"right of", K::Right, B, 1, false},
        {"to the right of", K::Right, B, 1, false},
        {"on the right of", K::Right, B, 1, false},
        {"on the right side of", K::Right, B, 1, false},
        {"to the right side of", K::Right, B, 1, false},
        {"right side of", K::Right, B, 1, false},
        {"right hand side of", K::Right, B, 1, false},
        {"in front of", K::Front, B, 1, false},
        {"front of", K::Front, B, 1, false},
        {"infront of", K::Front, B, 1, false},
        {"in the front of", K::Front, B, 1, false},
        {"at the front of", K::Front, B, 1, false},
        {"in front", K::Front, U, 1, true},
        {"infront", K::Front, U, 1, true},
        {"front", K::Front, U, 1, true},
        {"frontmost", K::Front, U, 1, true},
        {"behind", K::Behind, B, 1, false},
        {"in back of", K::Behind, B, 1, false},
        {"at the back of", K::Behind, B, 0.8f, false},
        {"in the back", K::Behind, U, 1, true},
        {"back", K::Behind, U, 0.7f, true},
        {"rear", K::Behind, U, 0.8f, true},
        {"in the rear", K::Behind, U, 1, true},
        {"backmost", K::Behind, U, 1, true},
        // Vertical and contact.
        {"on", K::On, B, 1, false},
        {"on top of", K::On, B, 1, false},
        {"top of", K::On, B, 1, false},
        {"atop", K::On, B, 1, false},
        {"onto", K::On, B, 1, false},
        {"upon", K::On, B, 1, false},
        {"on the top of", K::On, B, 1, false},
        {"resting on", K::On, B, 1, false},
        {"sitting on", K::On, B, 1, false},
        {"sits on", K::On, B, 1, false},
        {"placed on", K::On, B, 1, false},
        {"lying on", K::On, B, 1, false},
        {"laying on", K::On, B, 1, false},
        {"stacked on", K::On, B, 1, false},
        {"above", K::Above, B, 1, false},
        {"over", K::Above, B, 1, false},
        {"higher than", K::Above, B, 1, false},
        {"directly above", K::Above, B, 1, false},
        {"right above", K::Above, B, 1, false},
        {"under", K::Under, B, 1, false},
        {"underneath", K::Under, B, 1, false},
        {"below", K::Under, B, 1, false},
        {"beneath", K::Under, B, 1, false},
        {"lower than", K::Under, B, 1, false},
        {"underneath of", K::Under, B, 1, false},
        {"tucked under", K::Under, B, 1, false},
        {"tucked into", K::Under, B, 0.8f, false},
        {"pushed into", K::Under, B, 0.8f, false},
        {"pushed under", K::Under, B, 1, false},
        {"right under", K::Under, B, 1, false},
        {"in", K::Inside, B, 0.6f, false},
        {"inside", K::Inside, B, 1, false},
        {"inside of", K::Inside, B, 1, false},
        {"within", K::Inside, B, 1, false},
        {"into", K::Inside, B, 0.6f, false},
        {"between", K::Between, B, 1, false},
        {"in between", K::Between, B, 1, false},
        {"inbetween", K::Between, B, 1, false},
        {"sandwiched between", K::Between, B, 1, false},
        {"facing", K::Facing, B, 1, false},
        {"faces", K::Facing, B, 1, false},
        {"facing towards", K::Facing, B, 1, false},
        {"facing toward", K::Facing, B, 1, false},
        {"pointed at", K::Facing, B, 1, false},
        {"turned towards", K::Facing, B, 1, false},
        // Size and height over the candidates.
        {"largest", K::Largest, U, 1, true},
        {"biggest", K::Largest, U, 1, true},
        {"bigger", K::Largest, U, 1, true},
        {"larger", K::Largest, U, 1, true},
        {"big", K::Largest, U, 0.6f, true},
        {"large", K::Largest, U, 0.6f, true},
        {"huge", K::Largest, U, 0.6f, true},
        {"giant", K::Largest, U, 0.6f, true},
        {"wider", K::Largest, U, 0.8f, true},
        {"widest", K::Largest, U, 1, true},
        {"wide", K::Largest, U, 0.5f, true},
        {"smallest", K::Smallest, U, 1, true},
        {"smaller", K::Smallest, U, 1, true},
        {"small", K::Smallest, U, 0.6f, true},
        {"little", K::Smallest, U, 0.6f, true},
        {"tiny", K::Smallest, U, 0.6f, true},
        {"mini", K::Smallest, U, 0.5f, true},
        {"narrow", K::Smallest, U, 0.5f, true},
        {"narrower", K::Smallest, U, 0.8f, true},
        {"tallest", K::Tallest, U, 1, true},
        {"taller", K::Tallest, U, 1, true},
        {"tall", K::Tallest, U, 0.6f, true},
        {"shortest", K::Shortest, U, 1, true},
        {"shorter", K::Shortest, U, 1, true},
        {"short", K::Shortest, U, 0.6f, true},
        {"longest", K::Longest, U, 1, true},
        {"longer", K::Longest, U, 1, true},
        {"long", K::Longest, U, 0.5f, true},
        {"highest", K::Highest, U, 1, true},
        {"top", K::Highest, U, 0.8f, true},
        {"upper", K::Highest, U, 0.8f, true},
        {"uppermost", K::Highest, U, 1, true},
        {"topmost", K::Highest, U, 1, true},
        {"higher", K::Highest, U, 1, true},
        {"on top", K::Highest, U, 0.8f, true},
        {"lowest", K::Lowest, U, 1, true},
        {"bottom", K::Lowest, U, 0.8f, true},
        {"lower", K::Lowest, U, 0.8f, true},
        {"bottommost", K::Lowest, U, 1, true},
        // Places.
        {"middle", K::Middle, U, 1, true},
        {"center", K::Middle, U, 1, true},
        {"centre", K::Middle, U, 1, true},
        {"central", K::Middle, U, 1, true},
        {"corner", K::Corner, U, 1, true},
    };
    std::vector<Pattern> out;
    for (const auto& r : rows)
        out.push_back({split(r.text), r.kind, r.arity, r.strength, r.superlative});
    return out;
}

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
    static const std::vector<Pattern> patterns = build_patterns();
    std::vector<Trigger> out;
    for (size_t i = 0; i < tokens.size();) {
        const Pattern* best = nullptr;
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
            (best->words[0] == "back" && best->words.size() == 1 && !is_back_of_room(tokens, i))) {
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
