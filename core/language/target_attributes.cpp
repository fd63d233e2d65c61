// The target's own attributes: colour and shape words next to it ("the round brown table", "the chair
// is black"), colours ruled out ("not the white one"), and whether the description narrows a kind
// down ("the table by the door") or just describes the one object ("the table is brown").
#include "language/lexicon.h"
#include "language/mentions.h"
#include "language/parse_state.h"

#include <algorithm>

namespace sg {

void collect_target_attributes(const ParseState& st, TargetPhrase& target) {
    if (st.target_mention < 0) return;
    const auto& m = st.mentions[size_t(st.target_mention)];
    auto take = [&](size_t i) {
        const std::string& w = st.word(i);
        if (is_color_word(w) &&
            std::find(target.colors.begin(), target.colors.end(), w) == target.colors.end())
            target.colors.push_back(w);
        if (is_shape_word(w) &&
            std::find(target.shapes.begin(), target.shapes.end(), w) == target.shapes.end())
            target.shapes.push_back(w);
    };
    for (size_t i = m.begin >= 4 ? m.begin - 4 : 0; i < m.begin; ++i)
        if (st.trigger_at(i) < 0 && st.mention_at(i) < 0) take(i);
    // "the chair is black", "which is white in color"
    for (size_t i = m.end; i + 1 < st.tokens.size() && i < m.end + 4; ++i)
        if (is_present_copula(st.word(i)) && st.same_sentence(i, m.begin)) take(i + 1);
    // "the [small brown] table": describing words may come between the article and the noun.
    size_t article = m.begin;
    while (article > 0 && m.begin - article < 3 && st.word(article - 1) != "the" &&
           st.mention_at(article - 1) < 0 && !st.tokens[article - 1].is_punctuation())
        --article;
    const bool definite = article > 0 && st.word(article - 1) == "the";
    const bool narrowed =
        m.end < st.tokens.size() && !st.tokens[m.end].is_punctuation() && !is_describing_verb(st.word(m.end));
    target.restrictive = definite && narrowed;
    for (size_t i = 0; i + 1 < st.tokens.size(); ++i)
        if (is_negation_word(st.word(i)))
            for (size_t j = i + 1; j < st.tokens.size() && j < i + 4; ++j)
                if (is_color_word(st.word(j))) target.negated_colors.push_back(st.word(j));
}

} // namespace sg
