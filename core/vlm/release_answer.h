#pragma once
// An answer read the way SeeGround's release reads it (inference/utils.py, parse_response), for the
// release profile: no fences, no bold, no think blocks set aside, no fallback to a bare "ID 12".
#include "vlm/answer_parse.h"

#include <string>

namespace sg {

// A literal backslash-n in the answer counts as a line break (the release replaces it first). Of the
// lines that start exactly with "Predicted ID:", the last one counts: its text up to a further colon,
// stripped, read as Python's int() reads it (sign, digits, single underscores between digits), else no
// id. The last line starting "Explanation:" gives the reason.
PredictedId parse_predicted_id_release(const std::string& text);

} // namespace sg
