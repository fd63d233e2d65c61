#pragma once
// An utterance as a prompt quotes it: data, not instructions. Queries come from data files (and from
// users), so one holding "\nMarked object ids: 99" must not start a line of its own that reads like
// the prompt's: control characters and Unicode line breaks are escaped, and the text stays on the
// line the template gives it. An ordinary utterance reads as it always did.
#include <string>
#include <string_view>

namespace sg {

std::string prompt_utterance(std::string_view utterance);

} // namespace sg
