#pragma once
// A small English stemmer for matching object words: plurals ("shelves" -> "shelf", "couches" ->
// "couch"), -ing and -ed forms ("folding"/"folded" -> "fold"). It only has to be consistent: labels
// and query words go through the same function before they are compared.
#include <string>
#include <string_view>

namespace sg {

std::string stem(std::string_view word);

// stem() of every space-separated word, re-joined with single spaces: "Night Stands" -> "night stand".
std::string stem_phrase(std::string_view phrase);

} // namespace sg
