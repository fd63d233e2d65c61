#include "util/json_file.h"

#include "util/atomic_file.h"
#include "util/checked_number.h"
#include "util/error.h"
#include "util/input_file.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace sg {

namespace {
// The parser throws parse_error for bad syntax but out_of_range for a number too large for a double
// (1e999), found by fuzzing; both are bad input and must become an sg::Error naming the file.
Error json_error(const std::string& file, const nlohmann::json::exception& e) {
    if (const auto* p = dynamic_cast<const nlohmann::json::parse_error*>(&e))
        return Error(file, "invalid JSON at byte " + std::to_string(p->byte) + ": " + e.what());
    return Error(file, std::string("invalid JSON: ") + e.what());
}
} // namespace

nlohmann::json read_json_file(const std::filesystem::path& path) {
    require_regular_file(path);
    std::ifstream f(path);
    if (!f) throw Error(path.string(), std::filesystem::exists(path) ? "cannot open" : "no such file");
    try {
        return nlohmann::json::parse(f);
    } catch (const nlohmann::json::exception& e) {
        throw json_error(path.string(), e);
    }
}

nlohmann::json parse_json_text(std::string_view text, const std::string& name) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw json_error(name, e);
    }
}

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
    // Per-writer temporary names: two threads or processes writing the same file must not share one.
    write_file_atomic_shared(path, text);
}

const nlohmann::json& require_field(const nlohmann::json& obj, const std::string& field,
                                    const std::string& context) {
    if (!obj.is_object()) throw Error(context, "expected an object");
    auto it = obj.find(field);
    if (it == obj.end()) throw Error(context + "." + field, "missing");
    return *it;
}

int require_int(const nlohmann::json& obj, const std::string& field, const std::string& context) {
    const auto& v = require_field(obj, field, context);
    const std::string name = context + "." + field;
    // In int's range or refused: get<int>() would truncate 2^40 + 100 to 100 without a word.
    auto fit = [&](int64_t i) {
        return int(check_range(i, {double(INT32_MIN), double(INT32_MAX), "(32 bits)"}, name));
    };
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX))
        throw Error(name, "expected a whole number that fits 32 bits, got " + v.dump());
    if (v.is_number_integer()) return fit(v.get<int64_t>());
    if (v.is_string()) return fit(parse_integer(v.get_ref<const std::string&>(), name)); // some releases
    throw Error(name, "expected an integer, got " +
                          v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::string require_string(const nlohmann::json& obj, const std::string& field, const std::string& context) {
    const auto& v = require_field(obj, field, context);
    if (!v.is_string()) throw Error(context + "." + field, "expected a string, got " + v.dump());
    return v.get<std::string>();
}

} // namespace sg
