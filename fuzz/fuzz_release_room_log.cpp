// The release's room_info/<scene>.txt logs (import-release): a table and an image or sg::Error, never a
// crash. The reader is a hand-written scanner; std::regex recursed once per character of a real log's
// 1 MB image and overflowed the stack.
#include "eval/release_import.h"
#include "util/error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const sg::ReleaseRoomLog log = sg::parse_release_room_log(
            std::string(reinterpret_cast<const char*>(data), size), "room_info/x.txt");
        for (const auto& o : log.table) {
            // Every label is a piece of the input, so never longer than it.
            if (o.label.size() > size) __builtin_trap();
            (void)std::isfinite(o.box.center.x);
        }
    } catch (const sg::Error&) {
    }
    return 0;
}
