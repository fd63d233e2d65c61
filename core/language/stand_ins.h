#pragma once
// What to look for when a scene has nothing called what a description names as a reference: the
// things that sit where it is or that a labeller calls it instead ("the window" is often only its
// curtain or blinds in the object table; "the sink" its vanity or faucet). For a target too, but only
// when no label names it: a detector's "window" for the blinds beats every object as a candidate.
#include "language/label_match.h"

#include <string>
#include <vector>

namespace sg {

// Phrases to try in order, best first; empty when the phrase's object has no stand-ins.
std::vector<std::string> stand_ins(const std::string& phrase);

// The phrase's labels; when none matches, those of its first stand-in the scene has, by the stand-in's
// own name or a synonym only (a "closet door" stand-in must not become every door), scored
// `stand_in_score`.
std::vector<LabelScore> labels_or_stand_in(const std::string& phrase, const std::vector<std::string>& labels,
                                           float stand_in_score);

} // namespace sg
