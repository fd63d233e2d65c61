// PLY reader over arbitrary bytes: it must return content or throw sg::Error, nothing else. Any other
// exception escapes and libFuzzer reports it as a crash, which is what we want.
#include "scene/io.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const sg::PlyContent c =
            sg::read_ply_bytes(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
        // The reader promises parallel arrays and in-range faces; check it rather than trust it.
        if (!c.colors.empty() && c.colors.size() != c.positions.size()) __builtin_trap();
        if (!c.instance_ids.empty() && c.instance_ids.size() != c.positions.size()) __builtin_trap();
        for (const auto& f : c.faces)
            if (f.x >= c.positions.size() || f.y >= c.positions.size() || f.z >= c.positions.size())
                __builtin_trap();
    } catch (const sg::Error&) {
    }
    return 0;
}
