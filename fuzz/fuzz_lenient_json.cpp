// The lenient JSON extractor (quote, comma and literal repair before parsing): a value or nullopt, never
// an exception.
#include "vlm/answer_parse.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto j = sg::parse_lenient_json(std::string_view(reinterpret_cast<const char*>(data), size));
    if (j) (void)j->dump(); // what callers do with it next; dump throws on invalid UTF-8 in strings
    return 0;
}
