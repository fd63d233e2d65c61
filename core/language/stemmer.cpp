#include "language/stemmer.h"

#include <array>
#include <cctype>
#include <utility>

namespace sg {

namespace {
bool ends_with(std::string_view w, std::string_view s) {
    return w.size() >= s.size() && w.substr(w.size() - s.size()) == s;
}

bool has_vowel(std::string_view w) {
    return w.find_first_of("aeiouy") != std::string_view::npos;
}

bool is_vowel(char c) {
    return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
}

// Irregular plurals and words whose ending only looks like an inflection.
constexpr std::array<std::pair<std::string_view, std::string_view>, 40> kIrregular{{
    {"shelves", "shelf"},
    {"bookshelves", "bookshelf"},
    {"knives", "knife"},
    {"leaves", "leaf"},
    {"halves", "half"},
    {"people", "person"},
    {"men", "man"},
    {"women", "woman"},
    {"feet", "foot"},
    {"teeth", "tooth"},
    {"mice", "mouse"},
    {"children", "child"},
    {"clothes", "clothes"},
    {"glasses", "glass"},
    {"series", "series"},
    {"species", "species"},
    {"dishes", "dish"},
    {"boxes", "box"},
    {"bus", "bus"},
    {"gas", "gas"},
    {"this", "this"},
    {"its", "its"},
    {"is", "is"},
    {"was", "was"},
    {"has", "has"},
    {"does", "does"},
    {"yes", "yes"},
    {"us", "us"},
    {"lens", "lens"},
    {"canvas", "canvas"},
    {"chassis", "chassis"},
    {"stairs", "stair"},
    {"blinds", "blind"},
    {"pants", "pants"},
    {"scissors", "scissors"},
    {"dryers", "dryer"},
    {"ceiling", "ceiling"},
    {"bed", "bed"},
    {"shed", "shed"},
    {"red", "red"},
}};

// Nouns ending in -ing that are things, not actions; stripping would only make logs harder to read.
constexpr std::array<std::string_view, 22> kIngNouns{
    "ceiling", "railing", "painting",  "clothing", "drawing",  "building",  "thing",    "ring",
    "string",  "wing",    "spring",    "bedding",  "molding",  "siding",    "lighting", "flooring",
    "opening", "king",    "something", "nothing",  "anything", "everything"};

std::string strip_plural(std::string w) {
    if (w.size() <= 3) return w;
    if (ends_with(w, "ies") && w.size() > 4) return w.substr(0, w.size() - 3) + "y";
    if (ends_with(w, "sses") || ends_with(w, "ches") || ends_with(w, "shes") || ends_with(w, "xes") ||
        ends_with(w, "zes"))
        return w.substr(0, w.size() - 2);
    if (ends_with(w, "ss") || ends_with(w, "us") || ends_with(w, "is") || ends_with(w, "ous")) return w;
    if (w.back() == 's') return w.substr(0, w.size() - 1);
    return w;
}

// "sitting" -> "sit", "hanging" -> "hang", "facing" -> "face".
std::string strip_suffix_ing_ed(std::string w) {
    for (auto n : kIngNouns)
        if (w == n) return w;
    size_t cut = 0;
    if (ends_with(w, "ing") && w.size() >= 6)
        cut = 3;
    else if (ends_with(w, "ed") && w.size() >= 5 && !ends_with(w, "eed"))
        cut = 2;
    if (cut == 0) return w;
    std::string base = w.substr(0, w.size() - cut);
    if (!has_vowel(base)) return w;
    const size_t b = base.size();
    // Doubled final consonant: "sitting" -> "sit", but keep "ll"/"ss" ("rolling" -> "roll").
    if (b >= 3 && base[b - 1] == base[b - 2] && !is_vowel(base[b - 1]) && base[b - 1] != 'l' &&
        base[b - 1] != 's')
        return base.substr(0, b - 1);
    // "facing" -> "fac" -> "face": restore a silent e after consonant-vowel-consonant c/v/z/s endings.
    if (b >= 3 && (base[b - 1] == 'c' || base[b - 1] == 'v' || base[b - 1] == 'z') && is_vowel(base[b - 2]))
        return base + "e";
    return base;
}
} // namespace

std::string stem(std::string_view word) {
    std::string w;
    w.reserve(word.size());
    for (char c : word)
        w += char(std::tolower((unsigned char)c));
    for (const auto& [from, to] : kIrregular)
        if (w == from) return std::string(to);
    w = strip_plural(std::move(w));
    return strip_suffix_ing_ed(std::move(w));
}

std::string stem_phrase(std::string_view phrase) {
    std::string out, word;
    auto flush = [&] {
        if (word.empty()) return;
        if (!out.empty()) out += ' ';
        out += stem(word);
        word.clear();
    };
    for (char c : phrase) {
        if (std::isalnum((unsigned char)c))
            word += c;
        else
            flush();
    }
    flush();
    return out;
}

} // namespace sg
