// Query JSON Lines reader, through a file in /dev/shm (it only takes a path).
#include "eval/query.h"
#include "shm_file.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        (void)sg::read_queries_jsonl(sgfuzz::write_scratch("queries.jsonl", data, size));
    } catch (const sg::Error&) {
    }
    return 0;
}
