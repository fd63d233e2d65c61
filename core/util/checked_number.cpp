#include "util/checked_number.h"

#include "util/error.h"
#include "util/terminal_text.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>

namespace sg {

namespace {
[[noreturn]] void not_a_number(std::string_view text, const std::string& field, const char* what) {
    // Bounded: the text may be a whole file's worth of a JSON string.
    constexpr size_t kShown = 60;
    const std::string shown =
        text.size() <= kShown ? printable(text) : printable(text.substr(0, kShown)) + "...";
    throw Error(field, std::string("expected ") + what + ", got '" + shown + "'");
}

std::string range_text(const NumberRange& r) {
    std::string s = "from " + number_text(r.lo) + " to " + number_text(r.hi);
    if (r.unit && *r.unit) s += std::string(" ") + r.unit;
    return s;
}
} // namespace

std::string number_text(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

double parse_number(std::string_view text, const std::string& field) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first; // from_chars takes no '+', people write it
    double v = 0.0;
    // general: fixed or scientific, never hex; from_chars also reads "nan" and "inf", refused below.
    const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
    if (text.empty() || ec != std::errc() || end != last) not_a_number(text, field, "a number");
    if (!std::isfinite(v)) not_a_number(text, field, "a finite number");
    return v;
}

int64_t parse_integer(std::string_view text, const std::string& field) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first;
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) not_a_number(text, field, "a whole number that fits 64 bits");
    if (text.empty() || ec != std::errc() || end != last) not_a_number(text, field, "a whole number");
    return v;
}

double check_range(double value, const NumberRange& range, const std::string& field) {
    // Written so that NaN fails: it compares false both ways.
    if (!(value >= range.lo && value <= range.hi))
        throw Error(field, "expected a number " + range_text(range) + ", got " + number_text(value));
    return value;
}

int64_t check_range(int64_t value, const NumberRange& range, const std::string& field) {
    if (!(double(value) >= range.lo && double(value) <= range.hi))
        throw Error(field, "expected a whole number " + range_text(range) + ", got " + std::to_string(value));
    return value;
}

int parse_whole_number(std::string_view text, const NumberRange& range, const std::string& field) {
    const double v = parse_number(text, field);
    if (v != std::floor(v)) throw Error(field, "expected a whole number, got " + number_text(v));
    if (!(v >= range.lo && v <= range.hi))
        throw Error(field, "expected a whole number " + range_text(range) + ", got " + number_text(v));
    return checked_int(v, field);
}

int checked_int(double value, const std::string& field) {
    if (!(value >= double(INT_MIN) && value <= double(INT_MAX)))
        throw Error(field, "expected a whole number that fits 32 bits, got " + number_text(value));
    if (value != std::floor(value)) throw Error(field, "expected a whole number, got " + number_text(value));
    return int(value);
}

} // namespace sg
