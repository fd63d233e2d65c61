// The parser's word classes (core/language/lexicon.h): each takes its own words and none of the near
// misses a pass must not confuse with them (plurals, other tenses, neighbouring classes).
#include "language/lexicon.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace sg;

namespace {
using Class = bool (*)(const std::string&);

void check_class(Class in_class, const std::vector<std::string>& members,
                 const std::vector<std::string>& near_misses) {
    for (const auto& w : members) {
        INFO("member: '" << w << "'");
        CHECK(in_class(w));
    }
    for (const auto& w : near_misses) {
        INFO("near miss: '" << w << "'");
        CHECK_FALSE(in_class(w));
    }
}
} // namespace

TEST_CASE("lexicon: negations and possessives", "[language][lexicon]") {
    check_class(is_negation_word, {"not", "no", "without", "never", "neither", "nor", "except"},
                {"none", "nothing", "note", "knot", "with", "either", "excepting", ""});
    check_class(is_possessive, {"its", "his", "her", "your", "their", "my"},
                {"it", "he", "hers", "yours", "theirs", "mine", "our", "'s"});
    check_class(is_object_possessive, {"its", "their"}, {"it", "your", "my", "his", "theirs", "it's"});
}

TEST_CASE("lexicon: numbers, ordinals and counts", "[language][lexicon]") {
    CHECK(number_value("one") == 1);
    CHECK(number_value("six") == 6);
    CHECK(number_value("4") == 4);
    CHECK(number_value("seven") == 0);
    CHECK(number_value("ones") == 0);
    CHECK(number_value("first") == 0);
    CHECK(ordinal_value("third") == 3);
    CHECK(ordinal_value("2nd") == 2);
    CHECK(ordinal_value("last") == 1);
    CHECK(ordinal_value("three") == 0);
    CHECK(ordinal_value("lastly") == 0);

    CHECK(count_value("no") == 0);
    CHECK(count_value("zero") == 0);
    CHECK(count_value("two") == 2);
    CHECK(count_value("3") == 3);
    CHECK(count_value("most") == Relation::kMost);
    CHECK(count_value("more") == Relation::kMost);
    for (const char* w : {"fewest", "fewer", "least", "less"})
        CHECK(count_value(w) == Relation::kFewest);
    for (const char* w : {"none", "mostly", "few", "lesser", "seven", "several", "the", ""})
        CHECK(count_value(w) == -1);

    check_class(is_plural_count_word, {"two", "six", "5", "several", "multiple", "many"},
                {"one", "1", "some", "few", "second", "multiples"});
}

TEST_CASE("lexicon: side words", "[language][lexicon]") {
    check_class(is_side_word, {"left", "right", "front", "back", "top", "bottom", "upper", "lower"},
                {"lefts", "rightmost", "behind", "middle", "center", "side", "up", "down", "rear"});
    // "to the right next to", "top right next to": a side; "right next to" alone intensifies.
    check_class(marks_right_as_side,
                {"the", "to", "on", "far", "most", "your", "its", "their", "his", "her", "my", "upper",
                 "lower", "top", "bottom", "front", "back", "left"},
                {"a", "an", "is", "next", "in", "at", "by", "middle", "very", "it"});
    check_class(is_side_suffix, {"hand", "most"}, {"hands", "handed", "more", "side", "left"});
    CHECK(corner_side(RelationKind::Highest) == RelationKind::Behind); // "the top left corner": the far one
    CHECK(corner_side(RelationKind::Lowest) == RelationKind::Front);
    for (const auto k : {RelationKind::Left, RelationKind::Right, RelationKind::Front, RelationKind::Behind})
        CHECK(corner_side(k) == k);
    check_class(is_end_word, {"end", "ends", "head", "foot"},
                {"ending", "headboard", "feet", "side", "back"});
}

TEST_CASE("lexicon: articles, pronouns, copulas and prepositions", "[language][lexicon]") {
    check_class(is_article, {"the", "a", "an"}, {"this", "that", "one", "and", "th"});
    check_class(is_exclusion_opener, {"the", "a", "one", "that", "those"},
                {"an", "this", "ones", "next", "by"});
    check_class(is_viewer_word, {"you", "me", "us", "viewer"}, {"your", "my", "we", "viewers", "it", "door"});
    check_class(is_present_copula, {"is", "are"}, {"was", "were", "be", "'s", "s", "isnt"});
    check_class(is_copula, {"is", "are", "was", "were"}, {"be", "been", "has", "sits"});
    check_class(is_placement_verb, {"sits", "stands"}, {"sit", "stand", "sitting", "is"});
    check_class(is_describing_verb,
                {"is", "are", "was", "were", "has", "have", "looks", "sits", "stands", "'s"},
                {"with", "by", "near", "look", "s", "next"});
    check_class(is_possession_word, {"with", "has", "have"}, {"had", "having", "within", "without", "is"});
    check_class(is_back_pronoun, {"it", "them", "itself"}, {"its", "they", "themselves", "one", "this"});
    check_class(is_superlative_preposition, {"to", "from", "of"},
                {"off", "towards", "at", "too", "the", "closest"});
    check_class(is_toward_word, {"to", "towards", "toward"}, {"from", "onto", "into", "forward"});
    check_class(is_relative_pronoun, {"that", "which"}, {"who", "this", "what", "those"});
    check_class(is_entry_particle, {"in", "into", "through"}, {"at", "on", "inside", "thru", "from"});
    check_class(is_and_word, {"and", "&"}, {"or", "an", "plus", ","});
    check_class(is_clitic_s, {"s", "'s"}, {"is", "its", "ss", "'"});
    check_class(is_demonstrative, {"this", "these"}, {"that", "those", "the", "thus"});
    check_class(is_place_preposition,
                {"at", "in", "on", "by", "beyond", "across", "along", "against", "from", "near", "between",
                 "behind", "over", "under", "inside", "to", "of", "with"},
                {"the", "next", "is", "beside", "outside", "below", "above"});
    check_class(is_cue_preposition, {"of", "at", "in", "by", "from", "on"}, {"to", "near", "into", "with"});
}

TEST_CASE("lexicon: the words that end an anchor search or open a clause", "[language][lexicon]") {
    check_class(is_anchor_barrier,
                {"is", "were", "that", "which", "whose", "and", "but", "it", "your", "has", "with", "than",
                 "not", "they", "these", "can", "will"},
                {"the", "a", "of", "to", "next", "table", "isnt", "those", "could"});
    check_class(is_function_word, {"of", "on", "in", "at", "to", "the", "a", "an", "and", "by", "with"},
                {"night", "stand", "or", "from", "near", "onto", "is"});
    check_class(is_facing_subject, {"it", "its", "they", "that", "which", "who"},
                {"this", "you", "i", "we", "them", "chair"});
    check_class(opens_viewpoint_clause,
                {"when",     "while",   "if",   "as",   "are",  "you", "and",   "then",
                 "standing", "sitting", "we",   "i",    "am",   "now", "first", "before",
                 "after",    "youre",   "once", "from", "just", "be"},
                {"the", "is", "chair", "sit", "whenever", "it", "that"});
    check_class(is_intensified_by_right,
                {"next", "by", "beside", "above", "under", "behind", "near", "there", "here", "underneath",
                 "infront", "into", "where"},
                {"the", "of", "side", "corner", "left", "to", "front"});
    check_class(marks_back_as_room_side, {"the", "in", "at", "towards", "toward", "very", "far"},
                {"its", "to", "of", "on", "back", "a"});
}

TEST_CASE("lexicon: verbs and describing words", "[language][lexicon]") {
    check_class(is_color_word, {"white", "black", "grey", "gray", "golden", "navy", "turquoise", "tan"},
                {"whites", "blacker", "colored", "light", "dark", "wood", "color"});
    check_class(is_can_noun_context, {"the", "a", "small", "metal", "trash", "recycling", "another", "blue"},
                {"you", "i", "we", "it", "can", "will"});
    check_class(is_instruction_verb, {"pick", "choose", "select", "click", "find", "locate"},
                {"picked", "chosen", "tap", "press", "correct", "look"});
    check_class(marks_the_target,
                {"pick", "choose", "select", "click", "find", "locate", "correct", "want", "identify",
                 "target", "selected"},
                {"tap", "press", "wanted", "targets", "look", "is"});
    check_class(is_click_verb, {"click", "select", "choose", "pick", "tap", "press"},
                {"find", "locate", "clicked", "pressing"});
    check_class(is_shape_word,
                {"round", "circular", "square", "rectangular", "rectangle", "oval", "cylindrical", "l"},
                {"rounded", "circle", "squared", "long", "tall", "brown"});
    check_class(is_material_word, {"wooden", "wood", "metal"},
                {"woods", "metallic", "plastic", "glass", "dark"});
    check_class(is_shade_word, {"light", "dark"}, {"lights", "darker", "pale", "bright", "wood"});
    check_class(is_shaded_word, {"colored", "coloured", "toned", "wood"},
                {"color", "wooden", "tone", "brown"});
    check_class(is_turn_verb, {"facing", "faces", "face", "pointing", "points", "turned"},
                {"faced", "point", "turn", "turning", "looking", "left"});
    check_class(is_lead_verb, {"leads", "leading", "goes", "going", "opens", "opening"},
                {"lead", "go", "open", "opened", "went", "to"});
}

TEST_CASE("lexicon: a room word names the fixtures that make a part of the scan that room",
          "[language][lexicon]") {
    const std::vector<std::string> bath = {"toilet", "bathtub", "shower"};
    for (const char* w : {"bathroom", "restroom", "washroom", "lavatory"})
        CHECK(room_fixtures(w) == bath);
    CHECK(room_fixtures("kitchen") == std::vector<std::string>{"stove", "refrigerator", "oven", "microwave"});
    CHECK(room_fixtures("bedroom") == std::vector<std::string>{"bed"});
    CHECK(room_fixtures("livingroom") == std::vector<std::string>{"couch"});
    for (const char* w : {"bathrooms", "room", "living", "office", "hallway", "bath", ""})
        CHECK(room_fixtures(w).empty());
}
