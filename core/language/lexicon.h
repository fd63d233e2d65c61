#pragma once
// Word classes the parser's passes share: negations, possessives, numbers and ordinals. Internal to
// core/language.
#include <string>

namespace sg {

bool is_negation_word(const std::string& word); // not, no, without, never, neither, nor, except
bool is_possessive(const std::string& word);    // its, his, her, your, their, my
// 1..6 for "one".."six" and "1".."6"; 0 otherwise.
int number_value(const std::string& word);
// 1..6 for first..sixth (and 1st, 2nd...), 1 for "last"; 0 otherwise.
int ordinal_value(const std::string& word);

} // namespace sg
