#include "language/tokenizer.h"

#include "language/stemmer.h"

#include <cctype>

namespace sg {

namespace {
bool is_word_char(unsigned char c) {
    return std::isalnum(c) != 0;
}

void push_word(std::vector<Token>& out, const std::string& w) {
    if (!w.empty()) out.push_back({w, stem(w)});
}

// Contractions arrive both with apostrophes ("isn't") and, in the tokenised datasets, without
// ("isnt", "dont"); both spell a negation the parser must see.
void push_expanded(std::vector<Token>& out, const std::string& w, const std::string& suffix) {
    static const char* const kNegated[] = {"isnt",  "dont", "doesnt", "arent",
                                           "wasnt", "cant", "wont",   "didnt"};
    if (suffix == "t" && w.size() > 1 && w.back() == 'n') {
        std::string base = w.substr(0, w.size() - 1);
        if (base == "ca") base = "can";
        if (base == "wo") base = "will";
        push_word(out, base);
        push_word(out, "not");
        return;
    }
    if (suffix.empty()) {
        for (const char* n : kNegated)
            if (w == n) {
                push_word(out, w.substr(0, w.size() - (w == "cant" ? 1 : 2)));
                push_word(out, "not");
                return;
            }
    }
    push_word(out, w);
    if (suffix == "s" && (w == "it" || w == "that" || w == "there" || w == "what" || w == "here"))
        push_word(out, "is");
    else if (suffix == "re")
        push_word(out, "are");
    else if (suffix == "m")
        push_word(out, "am");
    // Any other "'s" is possessive and carries no meaning the parser uses.
}
} // namespace

std::vector<Token> tokenize(const std::string& text) {
    std::vector<Token> out;
    size_t i = 0;
    const size_t n = text.size();
    while (i < n) {
        const unsigned char c = text[i];
        if (is_word_char(c)) {
            std::string w;
            while (i < n && is_word_char((unsigned char)text[i]))
                w += char(std::tolower((unsigned char)text[i++]));
            std::string suffix;
            if (i + 1 < n && text[i] == '\'' && std::isalpha((unsigned char)text[i + 1])) {
                size_t j = i + 1;
                while (j < n && std::isalpha((unsigned char)text[j]))
                    suffix += char(std::tolower((unsigned char)text[j++]));
                i = j;
            }
            push_expanded(out, w, suffix);
        } else if (c == '.' || c == ',' || c == ';' || c == ':' || c == '?' || c == '!') {
            out.push_back({std::string(1, char(c)), std::string(1, char(c))});
            ++i;
        } else {
            ++i; // spaces, hyphens, quotes, brackets: separators only
        }
    }
    return out;
}

std::string join_text(const std::vector<Token>& tokens, size_t begin, size_t end) {
    std::string s;
    for (size_t i = begin; i < end && i < tokens.size(); ++i) {
        if (!s.empty()) s += ' ';
        s += tokens[i].text;
    }
    return s;
}

} // namespace sg
