#pragma once
// Finding the object words of an utterance: spans of tokens that name a vocabulary concept or one of
// the scene's labels, longest first ("night stand" is one mention, not "night" + "stand").
#include "language/tokenizer.h"

#include <string>
#include <vector>

namespace sg {

struct Mention {
    size_t begin = 0, end = 0; // token range [begin, end)
    std::string text;          // surface words, "night stands"
    std::string key;           // compact stemmed key, "nightstand"
    std::vector<int> concepts; // vocabulary concepts (may be empty for a label the vocabulary lacks)
    bool structural = false;   // wall, floor, corner, room, ...
    bool is_scene_label = false;
    bool pronoun = false; // "one"/"ones": refers back to an object named elsewhere
};

// scene_labels widen the vocabulary with whatever the object table calls things.
std::vector<Mention> find_mentions(const std::vector<Token>& tokens,
                                   const std::vector<std::string>& scene_labels);

} // namespace sg
