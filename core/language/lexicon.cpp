#include "language/lexicon.h"

#include <array>
#include <initializer_list>
#include <set>
#include <string_view>

namespace sg {

namespace {
// Small classes are scanned; the large ones, looked up for every word an anchor search passes, are
// sets built once.
bool among(std::initializer_list<std::string_view> words, const std::string& w) {
    for (const auto x : words)
        if (w == x) return true;
    return false;
}
} // namespace

bool is_negation_word(const std::string& w) {
    return among({"not", "no", "without", "never", "neither", "except", "nor"}, w);
}

bool is_possessive(const std::string& w) {
    return among({"its", "his", "her", "your", "their", "my"}, w);
}

bool is_object_possessive(const std::string& w) {
    return among({"its", "their"}, w);
}

int number_value(const std::string& w) {
    static constexpr std::array<std::string_view, 6> kWords = {"one", "two", "three", "four", "five", "six"};
    static constexpr std::array<std::string_view, 6> kDigits = {"1", "2", "3", "4", "5", "6"};
    for (size_t n = 0; n < kWords.size(); ++n)
        if (w == kWords[n] || w == kDigits[n]) return int(n) + 1;
    return 0;
}

int ordinal_value(const std::string& w) {
    static constexpr std::array<std::string_view, 6> kWords = {"first",  "second", "third",
                                                               "fourth", "fifth",  "sixth"};
    static constexpr std::array<std::string_view, 6> kShort = {"1st", "2nd", "3rd", "4th", "5th", "6th"};
    for (size_t n = 0; n < kWords.size(); ++n)
        if (w == kWords[n] || w == kShort[n]) return int(n) + 1;
    return w == "last" ? 1 : 0;
}

int count_value(const std::string& w) {
    if (among({"no", "zero"}, w)) return 0;
    if (among({"most", "more"}, w)) return Relation::kMost;
    if (among({"fewest", "fewer", "least", "less"}, w)) return Relation::kFewest;
    if (const int n = number_value(w); n > 0) return n;
    return -1;
}

bool is_plural_count_word(const std::string& w) {
    return number_value(w) >= 2 || among({"several", "multiple", "many"}, w);
}

bool is_side_word(const std::string& w) {
    return among({"left", "right", "front", "back", "top", "bottom", "upper", "lower"}, w);
}

bool marks_right_as_side(const std::string& w) {
    return among({"the", "to", "on", "far", "most"}, w) || is_possessive(w) || is_side_word(w);
}

bool is_intensified_by_right(const std::string& w) {
    static const std::set<std::string> kFollow = {
        "next",   "by",      "beside",  "above", "below", "under",   "in",     "on",         "behind",
        "across", "near",    "against", "at",    "there", "here",    "up",     "underneath", "beneath",
        "over",   "between", "infront", "along", "into",  "outside", "inside", "where"};
    return kFollow.count(w) > 0;
}

bool marks_back_as_room_side(const std::string& w) {
    return among({"the", "in", "at", "towards", "toward", "very", "far"}, w);
}

bool is_side_suffix(const std::string& w) {
    return among({"hand", "most"}, w);
}

RelationKind corner_side(RelationKind side) {
    if (side == RelationKind::Highest) return RelationKind::Behind;
    if (side == RelationKind::Lowest) return RelationKind::Front;
    return side;
}

bool is_end_word(const std::string& w) {
    return among({"end", "ends", "head", "foot"}, w);
}

bool is_article(const std::string& w) {
    return among({"the", "a", "an"}, w);
}

bool is_exclusion_opener(const std::string& w) {
    return among({"the", "a", "one", "that", "those"}, w);
}

bool is_viewer_word(const std::string& w) {
    return among({"you", "me", "us", "viewer"}, w);
}

bool is_present_copula(const std::string& w) {
    return among({"is", "are"}, w);
}

bool is_copula(const std::string& w) {
    return among({"is", "are", "was", "were"}, w);
}

bool is_placement_verb(const std::string& w) {
    return among({"sits", "stands"}, w);
}

bool is_describing_verb(const std::string& w) {
    return is_copula(w) || is_placement_verb(w) || among({"has", "have", "looks", "'s"}, w);
}

bool is_possession_word(const std::string& w) {
    return among({"with", "has", "have"}, w);
}

bool is_back_pronoun(const std::string& w) {
    return among({"it", "them", "itself"}, w);
}

bool is_superlative_preposition(const std::string& w) {
    return among({"to", "from", "of"}, w);
}

bool is_toward_word(const std::string& w) {
    return among({"to", "towards", "toward"}, w);
}

bool is_relative_pronoun(const std::string& w) {
    return among({"that", "which"}, w);
}

bool is_clitic_s(const std::string& w) {
    return among({"'s", "s"}, w);
}

bool is_demonstrative(const std::string& w) {
    return among({"this", "these"}, w);
}

bool is_place_preposition(const std::string& w) {
    return among({"at", "in", "on", "by", "beyond", "across", "along", "against", "from", "near", "between",
                  "behind", "over", "under", "inside", "to", "of", "with"},
                 w);
}

bool is_cue_preposition(const std::string& w) {
    return among({"of", "at", "in", "by", "from", "on"}, w);
}

bool is_anchor_barrier(const std::string& w) {
    static const std::set<std::string> kBarrier = {
        "is",    "are",   "was",  "were",    "be",   "that",  "which", "who", "whose", "where",
        "when",  "while", "and",  "but",     "or",   "it",    "its",   "you", "your",  "if",
        "there", "then",  "so",   "because", "has",  "have",  "with",  "as",  "than",  "not",
        "she",   "he",    "they", "them",    "this", "these", "also",  "can", "would", "will"};
    return kBarrier.count(w) > 0;
}

bool is_function_word(const std::string& w) {
    return among({"of", "on", "in", "at", "to", "the", "a", "an", "and", "by", "with"}, w);
}

bool is_facing_subject(const std::string& w) {
    return among({"it", "its", "they", "that", "which", "who"}, w);
}

bool opens_viewpoint_clause(const std::string& w) {
    static const std::set<std::string> kOpeners = {"when",  "while", "if",       "as",    "are",     "you",
                                                   "and",   "then",  "standing", "stand", "sitting", "we",
                                                   "i",     "am",    "now",      "again", "first",   "before",
                                                   "after", "youre", "once",     "from",  "just",    "be"};
    return kOpeners.count(w) > 0;
}

bool is_entry_particle(const std::string& w) {
    return among({"in", "into", "through"}, w);
}

bool is_and_word(const std::string& w) {
    return among({"and", "&"}, w);
}

bool is_instruction_verb(const std::string& w) {
    return among({"pick", "choose", "select", "click", "find", "locate"}, w);
}

bool marks_the_target(const std::string& w) {
    return is_instruction_verb(w) || among({"correct", "want", "identify", "target", "selected"}, w);
}

bool is_click_verb(const std::string& w) {
    return among({"click", "select", "choose", "pick", "tap", "press"}, w);
}

bool is_color_word(const std::string& w) {
    static const std::set<std::string> kColors = {"white", "black", "brown",  "gray",   "grey",     "blue",
                                                  "red",   "green", "yellow", "orange", "purple",   "pink",
                                                  "beige", "tan",   "silver", "gold",   "golden",   "maroon",
                                                  "teal",  "cream", "violet", "navy",   "turquoise"};
    return kColors.count(w) > 0;
}

bool is_can_noun_context(const std::string& prev) {
    static const std::set<std::string> kBefore = {
        "the",   "a",       "this",  "that",   "small", "large", "big",     "little", "tall",      "short",
        "metal", "plastic", "round", "square", "other", "trash", "garbage", "waste",  "recycling", "another"};
    return kBefore.count(prev) > 0 || is_color_word(prev);
}

bool is_compound_tail_word(const std::string& w) {
    return among({"box", "object", "thing", "item", "door"}, w);
}

bool is_plural_only_noun(const std::string& w) {
    return among({"clothes", "glasses", "pants", "scissors", "jeans", "sports", "shorts", "trousers"}, w);
}

bool is_shape_word(const std::string& w) {
    return among({"round", "circular", "square", "rectangular", "rectangle", "oval", "cylindrical", "l"}, w);
}

bool is_material_word(const std::string& w) {
    return among({"wooden", "wood", "metal"}, w);
}

bool is_shade_word(const std::string& w) {
    return among({"light", "dark"}, w);
}

bool is_shaded_word(const std::string& w) {
    return among({"colored", "coloured", "toned", "wood"}, w);
}

bool is_turn_verb(const std::string& w) {
    return among({"facing", "faces", "face", "pointing", "points", "turned"}, w);
}

bool is_lead_verb(const std::string& w) {
    return among({"leads", "leading", "goes", "going", "opens", "opening"}, w);
}

std::vector<std::string> room_fixtures(const std::string& room) {
    if (among({"bathroom", "restroom", "washroom", "lavatory"}, room)) return {"toilet", "bathtub", "shower"};
    if (room == "kitchen") return {"stove", "refrigerator", "oven", "microwave"};
    if (room == "bedroom") return {"bed"};
    if (room == "livingroom") return {"couch"};
    return {};
}

} // namespace sg
