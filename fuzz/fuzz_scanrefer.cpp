// ScanRefer JSON reader (core/eval/dataset_readers.h), through a file in /dev/shm. It skips bad entries
// and lists them as problems; only an unreadable file may throw, and then only sg::Error.
#include "eval/dataset_readers.h"
#include "shm_file.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const sg::QueryFile f = sg::read_scanrefer_json(sgfuzz::write_scratch("scanrefer.json", data, size));
        for (const auto& q : f.queries)
            if (q.text.id.empty()) __builtin_trap(); // results are keyed by id
    } catch (const sg::Error&) {
    }
    return 0;
}
