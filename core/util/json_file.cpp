#include "util/json_file.h"

#include "util/atomic_file.h"
#include "util/checked_number.h"
#include "util/error.h"
#include "util/input_file.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>

namespace sg {

namespace {
// A message from the parser quotes the token it stopped at ("last read: '...'"), which for an unclosed
// string is the rest of the file: cut it.
std::string bounded(std::string text, size_t max_bytes = 240) {
    if (text.size() <= max_bytes) return text;
    size_t cut = max_bytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut; // never split a UTF-8 sequence
    text.resize(cut);
    return text + "...";
}

// The parser throws parse_error for bad syntax but out_of_range for a number too large for a double
// (1e999), found by fuzzing; both are bad input and must become an sg::Error naming the file.
Error json_error(const std::string& file, const nlohmann::json::exception& e) {
    if (const auto* p = dynamic_cast<const nlohmann::json::parse_error*>(&e))
        return Error(file, "invalid JSON at byte " + std::to_string(p->byte) + ": " + bounded(e.what()));
    return Error(file, "invalid JSON: " + bounded(e.what()));
}

std::string size_text(size_t bytes) {
    return bytes >= (size_t(1) << 20) ? std::to_string(bytes >> 20) + " MiB"
                                      : std::to_string(bytes) + " bytes";
}
} // namespace

size_t json_depth_exceeded_at(std::string_view text, size_t max_depth) {
    size_t depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i; // the escaped character, a quote included, never ends the string
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string_view::npos;
}

nlohmann::json read_json_file(const std::filesystem::path& path, size_t max_bytes) {
    require_regular_file(path);
    require_size_at_most(path, max_bytes, "a JSON file");
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), std::filesystem::exists(path) ? "cannot open" : "no such file");
    std::string text;
    text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    return parse_json_text(text, path.string(), max_bytes);
}

nlohmann::json parse_json_text(std::string_view text, const std::string& name, size_t max_bytes) {
    if (text.size() > max_bytes)
        throw Error(name, "is " + size_text(text.size()) + ", over the limit of " + size_text(max_bytes) +
                              " for JSON text");
    if (const size_t at = json_depth_exceeded_at(text); at != std::string_view::npos)
        throw Error(name, "invalid JSON at byte " + std::to_string(at + 1) + ": nested deeper than " +
                              std::to_string(kMaxJsonDepth) + " levels");
    try {
        return nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw json_error(name, e);
    }
}

nlohmann::json try_parse_json(std::string_view text, size_t max_bytes) {
    if (text.size() > max_bytes || json_depth_exceeded_at(text) != std::string_view::npos)
        return nlohmann::json(nlohmann::json::value_t::discarded);
    try {
        return nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    } catch (const nlohmann::json::exception&) { // out_of_range (1e999) is thrown even without exceptions
        return nlohmann::json(nlohmann::json::value_t::discarded);
    }
}

std::string json_excerpt(const nlohmann::json& value, size_t max_chars) {
    using nlohmann::json;
    switch (value.type()) {
    case json::value_t::array:
        return "an array of " + std::to_string(value.size()) + " elements";
    case json::value_t::object:
        return "an object of " + std::to_string(value.size()) + " fields";
    case json::value_t::binary:
        return "binary data";
    case json::value_t::discarded:
        return "nothing";
    case json::value_t::string: {
        const auto& s = value.get_ref<const std::string&>();
        if (s.size() <= max_chars) return value.dump(-1, ' ', false, json::error_handler_t::replace);
        const std::string cut = bounded(s, max_chars);
        return json(cut.substr(0, cut.size() - 3)).dump(-1, ' ', false, json::error_handler_t::replace) +
               "... (" + std::to_string(s.size()) + " bytes)";
    }
    default:
        return value.dump();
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
        throw Error(name, "expected a whole number that fits 32 bits, got " + json_excerpt(v));
    if (v.is_number_integer()) return fit(v.get<int64_t>());
    if (v.is_string()) return fit(parse_integer(v.get_ref<const std::string&>(), name)); // some releases
    throw Error(name, "expected an integer, got " + json_excerpt(v));
}

std::string require_string(const nlohmann::json& obj, const std::string& field, const std::string& context) {
    const auto& v = require_field(obj, field, context);
    if (!v.is_string()) throw Error(context + "." + field, "expected a string, got " + json_excerpt(v));
    return v.get<std::string>();
}

} // namespace sg
