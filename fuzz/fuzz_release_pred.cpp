// The release's OUTPUT/pred/<scene>.json answer files (import-release): records whose ids fit an object
// id and whose boxes are finite, or sg::Error naming the file, never another exception.
#include "eval/release_import.h"
#include "util/error.h"

#include <climits>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A pred folder of one scene per process, on the RAM disk (see shm_file.h).
    static const std::filesystem::path dir = [] {
        const std::filesystem::path base =
            std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
        const auto d = base / ("seeground-fuzz-" + std::to_string(getpid())) / "pred";
        std::filesystem::create_directories(d);
        return d;
    }();
    {
        std::ofstream f(dir / "scene0000_00.json", std::ios::binary | std::ios::trunc);
        f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
        if (!f) __builtin_trap();
    }
    sg::ReleaseImportInput in;
    in.pred_dir = dir;
    try {
        const sg::ReleaseRun run = sg::read_release_run(in);
        for (const auto& r : run.records) {
            const auto& id = r["predicted_id"];
            if (!id.is_null() &&
                !(id.is_number_integer() && id.get<int64_t>() >= 0 && id.get<int64_t>() <= INT32_MAX))
                __builtin_trap();
            if (!r["predicted_box"].is_array() && !r["predicted_box"].is_null()) __builtin_trap();
            if (r["predicted_box"].is_array())
                for (const auto& x : r["predicted_box"])
                    if (!x.is_number()) __builtin_trap(); // written as null: a box that overflowed
            (void)r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        }
    } catch (const sg::Error&) {
    }
    return 0;
}
