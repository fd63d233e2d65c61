#pragma once
// The replay agent lives in core (the headless `figure` and `replay` use it too).
#include "agent/replay_agent.h"

namespace sg::ui {
using sg::RecordedAnswer;
using sg::ReplayAgent;
} // namespace sg::ui
