// Object lookup table (objects.json) reader: objects or sg::Error, never another exception.
#include "scene/io.h"
#include "util/error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const auto objects =
            sg::read_olt_text(std::string_view(reinterpret_cast<const char*>(data), size), "objects.json");
        // What the reader promises its callers: finite boxes with non-negative sizes.
        for (const auto& o : objects)
            for (int i = 0; i < 3; ++i)
                if (!std::isfinite(o.box.center[i]) || !(o.box.size[i] >= 0.0f)) __builtin_trap();
    } catch (const sg::Error&) {
    }
    return 0;
}
