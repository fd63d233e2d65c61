// results.jsonl read back by --resume: every kept record passes the record check (so the report can sum
// it) and every other line is a problem naming its line, never an exception or a crash.
#include "eval/record_check.h"
#include "eval/results_log.h"
#include "shm_file.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto path = sgfuzz::write_scratch("results.jsonl", data, size);
    try {
        sg::ResultsLog log(path, true);
        for (const auto& [id, record] : log.previous()) {
            try {
                sg::check_result_record(record, "kept");
            } catch (const sg::Error&) {
                __builtin_trap(); // the log kept a record the report would trip over
            }
            (void)record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        }
    } catch (const sg::Error&) {
    }
    return 0;
}
