#pragma once
// Word classes the parser's passes share: negations, possessives, numbers and ordinals, side words, and
// the small closed classes (copulas, articles, pronouns, prepositions, verbs) whose members a pass tests
// a token against. Where two passes used nearly the same list they share one class if the golden parse
// corpus reads the same with it, and keep two named classes where it does not. Internal to core/language.
#include "language/query_structure.h"

#include <string>
#include <vector>

namespace sg {

// --- negation, possession, numbers ------------------------------------------------------------------
bool is_negation_word(const std::string& word); // not, no, without, never, neither, nor, except
bool is_possessive(const std::string& word);    // its, his, her, your, their, my
// An object's own side or back, not the viewer's: "to its right", "with their backs to the wall".
bool is_object_possessive(const std::string& word); // its, their
// 1..6 for "one".."six" and "1".."6"; 0 otherwise.
int number_value(const std::string& word);
// 1..6 for first..sixth (and 1st, 2nd...), 1 for "last"; 0 otherwise.
int ordinal_value(const std::string& word);
// How many anchors a count word before them asks for ("with two chairs", "has no plant", "the most
// pillows"): the number, 0 for "no" / "zero", Relation::kMost, Relation::kFewest; -1 for no count word.
int count_value(const std::string& word);
// "several", "multiple", "many" and the numbers from two: a group is named, "one" stands for one of it.
bool is_plural_count_word(const std::string& word);

// --- side words ---------------------------------------------------------------------------------------
// A side of an object or of the room: left, right, front, back, top, bottom, upper, lower.
bool is_side_word(const std::string& word);
// Before "right", a word that makes it a side ("to the right next to", "its right", "top right")
// rather than an intensifier ("right next to"): "the", "to", "on", "far", "most", the possessives and
// the side words.
bool marks_right_as_side(const std::string& word);
// Words that go on a side word without changing it: "the left hand side", "the right most chair".
bool is_side_suffix(const std::string& word);
// The side of the room a side word picks for a corner: "the top left corner" is the far one (Behind),
// "the bottom corner" the near one (Front); left / right / front / behind stay what they are.
RelationKind corner_side(RelationKind side);
// What "right" may intensify: "right next to", "right above", "right there"; "right" is a side when
// marks_right_as_side says so of the word before.
bool is_intensified_by_right(const std::string& word);
// Before "back", a word that makes it the far side of the room: "the back", "in back", "towards the
// back", "the very back", "far back".
bool marks_back_as_room_side(const std::string& word);
// The ends of a long object: "at the end of the table", "the head of the bed", "its foot", "both ends";
// also the part of an object a viewer stands at ("at the foot of the bed").
bool is_end_word(const std::string& word);

// --- function words -----------------------------------------------------------------------------------
// "the", "a", "an".
bool is_article(const std::string& word);
// After a negation, words that make it rule out one object ("not the one by the door", "not that
// one") instead of denying a property ("not next to the door").
bool is_exclusion_opener(const std::string& word);
// The viewer as an anchor: "closest to you", "the farthest from me".
bool is_viewer_word(const std::string& word);
// "is", "are": the present copula that starts a description ("to the right is a chair"). Not "was" /
// "were": with them three ScanRefer dev parses change (a side word would place the next object).
bool is_present_copula(const std::string& word);
// "is", "are", "was", "were": a copula after a conjoined anchor starts a new clause.
bool is_copula(const std::string& word);
// "sits", "stands": verbs that place the subject like a copula ("to the left of it sits a lamp").
bool is_placement_verb(const std::string& word);
// After the target's noun, words that describe the one object ("the table is brown", "the chair has
// arms") instead of narrowing its kind down ("the table by the door").
bool is_describing_verb(const std::string& word);
// Words that give an object what follows: "a desk with a monitor", "the table has two chairs".
bool is_possession_word(const std::string& word);
// Pronouns that point back at an object named before: "next to it", "between them", "by itself".
bool is_back_pronoun(const std::string& word);
// After a distance superlative, the preposition of its anchor: "closest to", "farthest from",
// "furthest of"; without one, "the closest chair" is the chair that is closest (to the viewer).
bool is_superlative_preposition(const std::string& word);
// "to", "towards", "toward": a superlative that goes towards its anchor ("farthest to the foot").
bool is_toward_word(const std::string& word);
// "that", "which": a relative clause about the word before.
bool is_relative_pronoun(const std::string& word);
// "s" after "it" in the datasets' "it 's" (the tokenizer drops the apostrophe), and "'s".
bool is_clitic_s(const std::string& word);
// "this", "these": a demonstrative that points at the marked object ("there is a shirt on this chair").
bool is_demonstrative(const std::string& word);
// Prepositions that say where the marked thing is, not what it is: "it is [at] the end of the desk".
bool is_place_preposition(const std::string& word);
// Prepositions a viewpoint cue may run through to reach its object: "facing the foot [of] the bed",
// "standing [in] front of the tv".
bool is_cue_preposition(const std::string& word);
// Words that end the search for a relation's anchor: "next to the desk [that] ...", "near the bed
// [and] ...": verbs, conjunctions, relative and personal pronouns.
bool is_anchor_barrier(const std::string& word);
// Function words inside a span of words: the span is then matched word by word against the names
// ("cart on" is no "carton"), while "night stand" still joins into "nightstand".
bool is_function_word(const std::string& word);
// The subject of a facing verb that is the described object's own: "it is facing the table", "that
// faces the door", "its facing": no viewer stands anywhere.
bool is_facing_subject(const std::string& word);
// Words after which a facing / standing cue opens a viewpoint clause: "when facing", "if you are
// standing", "and looking at", "once sitting on".
bool opens_viewpoint_clause(const std::string& word);
// The particle of a two-word cue that enters the room: "walk in", "coming into", "walk through"; the
// viewer then stands at the door even when no object is named.
bool is_entry_particle(const std::string& word);
// "and", "&": a second anchor follows ("between the bed and the wall", "between the desk & door").
bool is_and_word(const std::string& word);

// --- verbs and describing words ---------------------------------------------------------------------
// Instructions to the reader, which end a viewpoint cue's object: "facing the door, [pick] the chair".
bool is_instruction_verb(const std::string& word);
// Words after which the target is named: the instructions and "correct", "want", "identify", "target",
// "selected" ("the correct chair", "you want the lamp").
bool marks_the_target(const std::string& word);
// Verbs whose preposition belongs to the instruction: "click [on] the chair" is no relation "on". Not
// "find" / "locate": "it is locate near the dining table" keeps its relation (a ScanRefer dev parse).
bool is_click_verb(const std::string& word);
// Colours: "the white chair", "light brown", "navy".
bool is_color_word(const std::string& word);
// Before "can", words that make it the trash can ("the small can", "a metal can"), not the verb ("you
// can see"): articles, demonstratives, sizes, materials, shapes, "trash" words and colours.
bool is_can_noun_context(const std::string& previous_word);
// Nouns that do not head a noun compound: the annotators' word for the marked box ("the shoe box", "the
// microwave object") and the parts of an object ("the oven door", "the kitchen cabinet doors").
bool is_compound_tail_word(const std::string& stem);
// Nouns used only in the plural ("clothes", "glasses"): they modify a compound as they are ("the clothes
// dryer"), where any other plural ends a phrase ("the kitchen cabinets sink and counter").
bool is_plural_only_noun(const std::string& word);
// Shapes of the target: "the round table", "the l shaped couch".
bool is_shape_word(const std::string& word);
// What an object is made of, used before its noun: "the wooden chair", "the metal cabinet".
bool is_material_word(const std::string& word);
// Shades before a colour or material: "light brown", "dark wood".
bool is_shade_word(const std::string& word);
// Besides a colour, what a shade may go with: "light colored", "dark toned", "dark wood".
bool is_shaded_word(const std::string& word);
// Verbs that say which way an object faces, not where it is: "facing left", "turned right".
bool is_turn_verb(const std::string& word);
// Verbs that lead a door somewhere: "the door that leads to the bathroom", "opening to the kitchen".
bool is_lead_verb(const std::string& word);
// What makes a part of a scan that room ("bathroom" -> toilet, bathtub, shower); empty for other
// words. Matched against the scene's labels like any anchor.
std::vector<std::string> room_fixtures(const std::string& room_word);

} // namespace sg
