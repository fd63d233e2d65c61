#pragma once
// Progress of a long evaluation on stderr: a bar with rate and ETA redrawn in place on a terminal,
// plain periodic lines otherwise (CI logs, nohup files), where carriage returns would be noise.
#include "eval/runner.h"

#include <string>

namespace sg::app {

class ProgressPrinter {
  public:
    explicit ProgressPrinter(std::string label);
    [[nodiscard]] bool terminal() const { return terminal_; }
    [[nodiscard]] double interval_s() const { return terminal_ ? 0.25 : 10.0; }
    void update(const EvalProgress& p);
    void finish(); // ends the bar's line

  private:
    std::string label_;
    bool terminal_;
    bool drawn_ = false;
};

} // namespace sg::app
