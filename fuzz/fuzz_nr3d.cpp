// Nr3D CSV reader (core/eval/dataset_readers.h, with its RFC 4180 record splitter), through a file in
// /dev/shm. Bad rows become problems; only an unreadable file or a missing column may throw sg::Error.
#include "eval/dataset_readers.h"
#include "shm_file.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const sg::QueryFile f = sg::read_nr3d_csv(sgfuzz::write_scratch("nr3d.csv", data, size));
        for (const auto& q : f.queries)
            if (q.text.id.empty()) __builtin_trap(); // results are keyed by id
    } catch (const sg::Error&) {
    }
    return 0;
}
