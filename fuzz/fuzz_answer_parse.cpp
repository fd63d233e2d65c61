// Readers of model answers. A bad answer is data, so these may not throw at all: any exception, crash,
// hang or sanitizer report is a finding. The first byte picks the reader so one corpus serves both.
#include "vlm/answer_parse.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    if (data[0] & 1) {
        const sg::TargetAnchor r = sg::parse_target_anchor(text);
        if (r.target.empty() && !r.raw.is_null()) __builtin_trap(); // raw only comes with a target
    } else {
        (void)sg::parse_predicted_id(text);
    }
    return 0;
}
