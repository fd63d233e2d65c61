#pragma once
// The results file reader lives in core (the headless `figure` and `replay` read it too).
#include "eval/result_rows.h"

namespace sg::ui {
using sg::fill_from_queries;
using sg::parse_result_row;
using sg::read_results_jsonl;
using sg::recorded_scene_roots;
using sg::RecordedRoots;
using sg::ResultRow;
} // namespace sg::ui
