#include "language/lexicon.h"

#include <array>
#include <string_view>

namespace sg {

namespace {
template <size_t N> bool among(const std::array<std::string_view, N>& words, const std::string& w) {
    for (const auto x : words)
        if (w == x) return true;
    return false;
}
} // namespace

bool is_negation_word(const std::string& w) {
    static constexpr std::array<std::string_view, 7> kWords = {"not",     "no",     "without", "never",
                                                               "neither", "except", "nor"};
    return among(kWords, w);
}

bool is_possessive(const std::string& w) {
    static constexpr std::array<std::string_view, 6> kWords = {"its", "his", "her", "your", "their", "my"};
    return among(kWords, w);
}

int number_value(const std::string& w) {
    static constexpr std::array<std::string_view, 6> kWords = {"one", "two", "three", "four", "five", "six"};
    static constexpr std::array<std::string_view, 6> kDigits = {"1", "2", "3", "4", "5", "6"};
    for (size_t n = 0; n < kWords.size(); ++n)
        if (w == kWords[n] || w == kDigits[n]) return int(n) + 1;
    return 0;
}

int ordinal_value(const std::string& w) {
    static constexpr std::array<std::string_view, 6> kWords = {"first",  "second", "third",
                                                               "fourth", "fifth",  "sixth"};
    static constexpr std::array<std::string_view, 6> kShort = {"1st", "2nd", "3rd", "4th", "5th", "6th"};
    for (size_t n = 0; n < kWords.size(); ++n)
        if (w == kWords[n] || w == kShort[n]) return int(n) + 1;
    return w == "last" ? 1 : 0;
}

} // namespace sg
