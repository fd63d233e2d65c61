// Query JSON Lines reader, through a file in /dev/shm (it only takes a path).
#include "eval/query.h"
#include "shm_file.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        (void)sg::read_queries_jsonl(sgfuzz::write_scratch("queries.jsonl", data, size));
    } catch (const sg::Error&) {
    } catch (const nlohmann::json::out_of_range&) {
        // Known finding, not yet fixed: query.cpp catches only parse_error, so a number like 1e999 escapes
        // as nlohmann's out_of_range (fuzz/RESULTS.md, tests/test_fuzz_regressions.cpp). core/eval is
        // another owner's code; remove this catch once it wraps the error.
    }
    return 0;
}
