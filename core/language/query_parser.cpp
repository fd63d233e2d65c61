#include "language/query_parser.h"

#include "language/label_match.h"
#include "language/lexicon.h"
#include "language/mentions.h"
#include "language/parse_state.h"

namespace sg {

namespace {
// "next to a blue and black backpack": the "and" is inside one object's description, not a new clause.
bool joins_colours(const ParseState& st, size_t i) {
    return i > 0 && st.word(i) == "and" && is_color_word(st.word(i - 1)) && is_color_word(st.word(i + 1));
}
} // namespace

int anchor_after(const ParseState& st, size_t pos, size_t max_words) {
    for (size_t i = pos; i < st.tokens.size() && i < pos + max_words; ++i) {
        if (st.tokens[i].is_punctuation()) return -1;
        if (const int m = st.mention_at(i); m >= 0) return m;
        // Adjectives that are also relation words ("next to the [tall] desk") do not end the search.
        if (const int t = st.trigger_at(i); t >= 0 && st.triggers[size_t(t)].arity == Arity::Binary)
            return -1;
        if (is_anchor_barrier(st.word(i)) && !joins_colours(st, i)) return -1;
    }
    return -1;
}

namespace {
// "on the left bed" is "on [the left bed]", not "on the left" of the target: split the phrase into
// the preposition (a relation to the bed) and the side word (which picks one of the beds).
void split_side_before_object(ParseState& st) {
    std::vector<Trigger> out;
    for (const auto& t : st.triggers) {
        const size_t n = t.end - t.begin;
        const bool side = (t.kind == RelationKind::Left || t.kind == RelationKind::Right) && n == 3 &&
                          (st.word(t.begin + 1) == "the" || st.word(t.begin + 1) == "your");
        size_t after = t.end;
        while (is_side_suffix(st.word(after)))
            ++after;
        const int m = side ? st.mention_at(after) : -1;
        if (m < 0 || !st.is_object(st.mentions[size_t(m)])) {
            out.push_back(t);
            continue;
        }
        const std::string& prep = st.word(t.begin);
        const RelationKind k = prep == "on"   ? RelationKind::On
                               : prep == "in" ? RelationKind::Inside
                                              : RelationKind::Near;
        out.push_back({t.begin, t.begin + 1, k, Arity::Binary, 1.0f, false});
        out.push_back({t.begin + 2, t.begin + 3, t.kind, Arity::Unary, 1.0f, true});
    }
    st.triggers = std::move(out);
}
} // namespace

bool ParseState::names_scene_object(const Mention& m) const {
    return m.is_scene_label || (scene_labels && !score_labels(m.text, *scene_labels).empty());
}

QueryStructure parse_query(const std::string& utterance, const std::vector<std::string>& scene_labels) {
    ParseState st;
    st.scene_labels = &scene_labels;
    st.tokens = tokenize(utterance);
    st.mentions = find_mentions(st.tokens, scene_labels);
    std::vector<bool> in_mention(st.tokens.size(), false);
    for (const auto& m : st.mentions)
        if (!m.pronoun && !m.structural)
            for (size_t i = m.begin; i < m.end; ++i)
                in_mention[i] = true;
    st.triggers = find_triggers(st.tokens, in_mention);
    // "click on the chair": the "on" belongs to the instruction, not to the chair.
    std::erase_if(st.triggers, [&](const Trigger& t) {
        return t.begin > 0 && is_click_verb(st.tokens[t.begin - 1].text);
    });
    split_side_before_object(st);
    st.sentence_of.assign(st.tokens.size(), 0);
    int sentence = 0;
    for (size_t i = 0; i < st.tokens.size(); ++i) {
        st.sentence_of[i] = sentence;
        const auto& w = st.tokens[i].text;
        if (w == "." || w == "?" || w == "!" || w == ";") ++sentence;
    }
    st.in_viewpoint.assign(st.tokens.size(), false);

    detect_viewpoint(st);
    choose_target(st);

    QueryStructure q;
    for (const auto& m : st.mentions)
        if (!m.pronoun) q.mentions.push_back(m.text);
    if (st.target_mention >= 0) q.target.phrase = st.mentions[size_t(st.target_mention)].text;
    q.target_reason = st.target_reason;
    q.viewpoint = st.viewpoint;
    q.relations = bind_relations(st, q.target);
    return q;
}

} // namespace sg
