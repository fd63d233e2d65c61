#pragma once
// Splitting an utterance into lower-case word tokens. Sentence punctuation is kept as its own token
// because clause boundaries matter to the parser ("the chair . it is next to the table .").
#include <cctype>
#include <string>
#include <vector>

namespace sg {

struct Token {
    std::string text; // lower-case surface form ("chairs", "not", ".")
    std::string stem; // stem(text); punctuation stems to itself
    [[nodiscard]] bool is_punctuation() const {
        return !text.empty() && !std::isalnum((unsigned char)text[0]);
    }
};

// Lower-cases, expands contractions ("isn't" -> "is not", "it's" -> "it is"), drops possessive "'s",
// splits "right-most" into "right" "most" and keeps . , ; : ? ! as tokens.
std::vector<Token> tokenize(const std::string& text);

// Tokens' surface forms joined by single spaces (for logs and phrases).
std::string join_text(const std::vector<Token>& tokens, size_t begin, size_t end);

} // namespace sg
