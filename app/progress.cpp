#include "progress.h"

#include <cstdio>
#include <unistd.h>

namespace sg::app {

ProgressPrinter::ProgressPrinter(std::string label) : label_(std::move(label)), terminal_(::isatty(2) == 1) {}

void ProgressPrinter::update(const EvalProgress& p) {
    const double rate = p.elapsed_s > 0 ? double(p.done) / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? double(p.pending - p.done) / rate : 0.0;
    const double frac = p.pending ? double(p.done) / double(p.pending) : 1.0;
    if (terminal_) {
        constexpr int kWidth = 30;
        const int fill = int(frac * kWidth);
        std::string bar(size_t(fill), '#');
        bar.resize(kWidth, '.');
        std::fprintf(stderr, "\r%s [%s] %zu/%zu %5.1f%%  %.1f q/s  ETA %.0f s  errors %zu   ", label_.c_str(),
                     bar.c_str(), p.done, p.pending, 100.0 * frac, rate, eta, p.errors);
        drawn_ = true;
    } else {
        std::fprintf(stderr, "%s: %zu/%zu (%.1f%%), %.1f queries/s, ETA %.0f s, %zu errors\n", label_.c_str(),
                     p.done, p.pending, 100.0 * frac, rate, eta, p.errors);
    }
    std::fflush(stderr);
}

void ProgressPrinter::finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

} // namespace sg::app
