#include "language/mentions.h"

#include "language/lexicon.h"
#include "language/stemmer.h"
#include "language/vocabulary.h"

#include <algorithm>
#include <set>

namespace sg {

namespace {
std::string span_key(const std::vector<Token>& tokens, size_t b, size_t e) {
    std::string k;
    for (size_t i = b; i < e; ++i)
        k += tokens[i].stem;
    return k;
}

std::string spaced_key(const std::vector<Token>& tokens, size_t b, size_t e) {
    std::string k;
    for (size_t i = b; i < e; ++i)
        k += (k.empty() ? "" : " ") + tokens[i].stem;
    return k;
}

bool has_function_word(const std::vector<Token>& tokens, size_t b, size_t e) {
    for (size_t i = b; i < e; ++i)
        if (is_function_word(tokens[i].text)) return true;
    return false;
}

bool crosses_punctuation(const std::vector<Token>& tokens, size_t b, size_t e) {
    for (size_t i = b; i < e; ++i)
        if (tokens[i].is_punctuation()) return true;
    return false;
}

// "light brown", "dark grey" are colours, not a light and a mention of grey.
bool is_shade_modifier(const std::vector<Token>& tokens, size_t i) {
    const auto& w = tokens[i].text;
    if (!is_shade_word(w) || i + 1 >= tokens.size()) return false;
    return is_color_word(tokens[i + 1].text) || is_shaded_word(tokens[i + 1].text);
}
// "seated", "boxed", "carpeted" stem to object words but describe; a lone word that only matches
// after losing -ed / -ing is not a mention.
bool is_inflected_verb(const Token& t) {
    const std::string& w = t.text;
    const bool ed = w.size() > 4 && w.compare(w.size() - 2, 2, "ed") == 0;
    const bool ing = w.size() > 5 && w.compare(w.size() - 3, 3, "ing") == 0;
    return (ed || ing) && t.stem != w;
}
} // namespace

std::vector<Mention> find_mentions(const std::vector<Token>& tokens,
                                   const std::vector<std::string>& scene_labels) {
    const Vocabulary& vocab = Vocabulary::builtin();
    std::set<std::string> label_keys, spaced_labels;
    size_t longest = vocab.longest_form_words();
    for (const auto& l : scene_labels) {
        const std::string s = stem_phrase(l);
        label_keys.insert(compact_key(s));
        spaced_labels.insert(s);
        longest = std::max(longest, size_t(std::count(s.begin(), s.end(), ' ') + 1));
    }
    // The longest object phrase starting at token i, its length (0 for none) and mention in `m`.
    const auto object_at = [&](size_t i, Mention& m) -> size_t {
        const size_t left = i < tokens.size() ? tokens.size() - i : 0;
        for (size_t len = std::min(longest, left); len >= 1; --len) {
            if (crosses_punctuation(tokens, i, i + len)) continue;
            const std::string key = span_key(tokens, i, i + len);
            bool is_label = label_keys.count(key) > 0;
            auto concepts = vocab.find(key);
            // Joining words is for "night stand" = "nightstand"; "cart on" is not a carton.
            if (len > 1 && has_function_word(tokens, i, i + len)) {
                const std::string spaced = spaced_key(tokens, i, i + len);
                is_label = spaced_labels.count(spaced) > 0;
                concepts = vocab.find_spaced(spaced);
            }
            if (!is_label && concepts.empty()) continue;
            if (len == 1 && is_inflected_verb(tokens[i])) continue;
            m.begin = i;
            m.end = i + len;
            m.text = join_text(tokens, i, i + len);
            m.key = key;
            m.concepts = concepts;
            m.is_scene_label = is_label;
            m.structural = !is_label && std::all_of(concepts.begin(), concepts.end(),
                                                    [&](int c) { return vocab.concept_at(c).structural; });
            return len;
        }
        return 0;
    };
    std::vector<Mention> out;
    for (size_t i = 0; i < tokens.size();) {
        if (tokens[i].is_punctuation() || is_shade_modifier(tokens, i)) {
            ++i;
            continue;
        }
        // "the others", "the rest of them": the target's own kind, like "the other ones".
        const bool group =
            (tokens[i].text == "others" || tokens[i].text == "rest") && i > 0 && tokens[i - 1].text == "the";
        // "only one chair" counts chairs; "the one by the door" stands for the target.
        Mention next;
        if ((tokens[i].text == "one" && object_at(i + 1, next) == 0) || tokens[i].text == "ones" || group) {
            Mention m;
            m.begin = i;
            m.end = i + 1;
            m.text = tokens[i].text;
            m.key = "one";
            m.pronoun = true;
            out.push_back(m);
            ++i;
            continue;
        }
        Mention best;
        size_t matched = object_at(i, best);
        // "the small can": a trash can; "you can see" is a verb.
        if (matched == 0 && tokens[i].text == "can" && i > 0 && is_can_noun_context(tokens[i - 1].text)) {
            best.begin = i;
            best.end = i + 1;
            best.text = "can";
            best.key = "can";
            best.concepts = vocab.find("trash can");
            matched = 1;
        }
        // "closet to the door" is a typo of "closest to", not a closet.
        if (matched == 0 || (best.key == "closet" && i + 1 < tokens.size() && tokens[i + 1].text == "to")) {
            ++i;
            continue;
        }
        out.push_back(best);
        i += matched;
    }
    // A room word right before an object only says which one: "the bathroom door", "the wall shelf".
    std::vector<Mention> kept;
    for (size_t k = 0; k < out.size(); ++k) {
        const bool modifier =
            out[k].structural && k + 1 < out.size() && out[k + 1].begin == out[k].end && !out[k + 1].pronoun;
        if (!modifier) kept.push_back(out[k]);
    }
    return kept;
}

} // namespace sg
