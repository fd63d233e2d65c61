#pragma once
// Numbers from the command line, the inspector's fields and data files, checked where they enter: a NaN
// or an infinity that reaches a camera makes every projected pixel NaN, and int(NaN) as an index crashed
// the visibility pass. Each check names the field in its sg::Error.
#include <cstdint>
#include <string>
#include <string_view>

namespace sg {

// A closed range with the unit its message gives ("degrees", "metres"; may be empty).
struct NumberRange {
    double lo;
    double hi;
    const char* unit = "";
};

// The whole text as a finite decimal number ("1.5", "-2e3"); refuses "nan", "inf", "1e999", "0x10",
// trailing characters and empty text. Throws sg::Error("<field>", "expected a number, got '<text>'").
double parse_number(std::string_view text, const std::string& field);
// The whole text as a whole number that fits int64_t.
int64_t parse_integer(std::string_view text, const std::string& field);

// value when it is finite and inside range; else sg::Error "<field>: expected a number from lo to hi
// <unit>, got <value>".
double check_range(double value, const NumberRange& range, const std::string& field);
// The same for a whole number (the message says "a whole number").
int64_t check_range(int64_t value, const NumberRange& range, const std::string& field);

// The one parser of a whole-number option or field: the text as parse_number reads it ("1e3" is 1000;
// hex, "1.5" and trailing characters are refused), inside range, as an int. Every count a user types
// goes through it, so "-1", "1e9" and "0x10" get the same answer from every option.
int parse_whole_number(std::string_view text, const NumberRange& range, const std::string& field);

// value as an int: sg::Error "<field>: expected a whole number that fits 32 bits, got <value>" (checked
// before the cast: int(1e20) is undefined behaviour) or "... expected a whole number, got 1.5".
int checked_int(double value, const std::string& field);

// A number as the message quotes it: "nan", "inf", "1e+39", "0.25".
std::string number_text(double value);

} // namespace sg
