#pragma once
// What to look for when a scene has nothing called what a description names as a reference: the
// things that sit where it is or that a labeller calls it instead ("the window" is often only its
// curtain or blinds in the object table; "the sink" its vanity or faucet). Used for anchors only; a
// target is never replaced by a stand-in.
#include <string>
#include <vector>

namespace sg {

// Phrases to try in order, best first; empty when the phrase's object has no stand-ins.
std::vector<std::string> stand_ins(const std::string& phrase);

} // namespace sg
