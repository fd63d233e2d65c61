// Which mention is the target. Usually the first object named, but not the one after "facing" /
// "looking at" (the viewpoint), not one that a relation word introduces ("next to the bed is the
// nightstand"), and "it is the X" / "choose the X" point at X even when it comes later.
#include "language/lexicon.h"
#include "language/parse_state.h"

namespace sg {

namespace {
// Does a relation word introduce mention m ("next to [the bed]")? Then m is an anchor.
bool is_introduced_anchor(const ParseState& st, int m) {
    for (const auto& t : st.triggers) {
        if (t.arity != Arity::Binary || t.end > st.mentions[size_t(m)].begin) continue;
        if (anchor_after(st, t.end) != m) continue;
        // "the closest chair to the door": the chair is what is closest, the door the anchor.
        // "the nearest chair" alone: the chair is still the subject.
        const std::string& last = st.word(t.end - 1);
        const bool superlative_subject =
            (t.kind == RelationKind::Closest || t.kind == RelationKind::Farthest) &&
            !is_superlative_preposition(last);
        if (!superlative_subject) return true;
    }
    return false;
}

// "it is the X", "select the X", "the correct X": the mention the marker points at, or -1.
// "there is a shirt on top of [this chair]": the demonstrative names the target wherever it stands.
int demonstrative_mention(const ParseState& st) {
    for (size_t i = 0; i + 1 < st.tokens.size(); ++i) {
        const std::string& w = st.word(i);
        if (!is_demonstrative(w) || st.in_viewpoint[i]) continue;
        // Sentence-initial "this desk is ..." is the plain first mention; a later "in front of this
        // table" then names the same object again, by another word.
        const bool opens = i == 0 || st.tokens[i - 1].is_punctuation();
        for (size_t j = i + 1; j < st.tokens.size() && j < i + 4; ++j) {
            const int m = st.mention_at(j);
            if (m >= 0) {
                if (st.is_object(st.mentions[size_t(m)]) && !st.is_viewpoint(m)) return opens ? -1 : m;
                break;
            }
            if (st.tokens[j].is_punctuation() || st.trigger_at(j) >= 0 || st.word(j) == "is") break;
        }
    }
    return -1;
}

int marked_mention(const ParseState& st) {
    for (size_t i = 0; i < st.tokens.size(); ++i) {
        if (st.in_viewpoint[i]) continue;
        size_t start = 0;
        const std::string& w = st.word(i);
        if ((w == "it" || w == "this") && st.word(i + 1) == "is")
            start = i + 2;
        else if (w == "its" && is_article(st.word(i + 1))) // "its the"
            start = i + 1;
        else if (w == "object" && st.word(i + 1) == "is") // "the highlighted object is the chair"
            start = i + 2;
        else if (w == "look" && st.word(i + 1) == "for")
            start = i + 2;
        else if (marks_the_target(w))
            start = i + 1;
        else
            continue;
        for (size_t j = start; j < st.tokens.size() && j < start + 5; ++j) {
            if (st.tokens[j].is_punctuation()) break;
            const int m = st.mention_at(j);
            if (m >= 0 && !st.is_viewpoint(m) && !st.mentions[size_t(m)].structural) return m;
            // "it is the farthest end table": adjectives may stand between, relations may not.
            if (const int t = st.trigger_at(j); t >= 0 && st.triggers[size_t(t)].arity == Arity::Binary) {
                const std::string& last = st.word(st.triggers[size_t(t)].end - 1);
                if (!st.triggers[size_t(t)].superlative || is_superlative_preposition(last)) break;
            }
            const std::string& x = st.word(j);
            if (x == "is" || is_relative_pronoun(x)) break;
            // "it is beyond the table", "it is at the end of the desk": a place, not a name.
            if (is_place_preposition(x)) break;
        }
    }
    return -1;
}

// "one" stands for an object named elsewhere: "one of the chairs", the thing faced, or the first object.
int resolve_pronoun(const ParseState& st, int m, int fallback) {
    const auto& p = st.mentions[size_t(m)];
    if (st.word(p.end) == "of") {
        const int next = anchor_after(st, p.end, 5);
        if (next >= 0 && st.is_object(st.mentions[size_t(next)])) return next;
    }
    // "the desk with three computers under it, the one in the middle": the counted group.
    for (int k = m - 1; k >= 0; --k) {
        const auto& prev = st.mentions[size_t(k)];
        if (!st.is_object(prev) || st.is_viewpoint(k)) continue;
        const std::string& w = prev.begin > 0 ? st.word(prev.begin - 1) : std::string();
        const std::string& w2 = prev.begin > 1 ? st.word(prev.begin - 2) : std::string();
        if (is_plural_count_word(w) || is_plural_count_word(w2)) return k;
    }
    // "there are five pillows, select the one in front": an object named before it, not the one faced.
    if (fallback >= 0 && st.mentions[size_t(fallback)].end <= p.begin) return fallback;
    if (st.viewpoint_mention >= 0) return st.viewpoint_mention;
    return fallback;
}
} // namespace

namespace {
int pick_target(ParseState& st) {
    int first_free = -1, first_object = -1;
    for (size_t k = 0; k < st.mentions.size(); ++k) {
        const auto& m = st.mentions[k];
        if (!st.is_object(m) || st.is_viewpoint(int(k))) continue;
        if (first_object < 0) first_object = int(k);
        if (first_free < 0 && !is_introduced_anchor(st, int(k))) first_free = int(k);
    }
    const int fallback = first_free >= 0     ? first_free
                         : first_object >= 0 ? first_object
                                             : st.viewpoint_mention;

    if (const int shown = demonstrative_mention(st); shown >= 0) {
        st.target_reason = "named after 'this'";
        return shown;
    }
    if (const int marked = marked_mention(st); marked >= 0) {
        const int t = st.mentions[size_t(marked)].pronoun ? resolve_pronoun(st, marked, fallback) : marked;
        st.target_reason = "named after '" + st.word(st.mentions[size_t(marked)].begin - 1) + "'";
        if (t >= 0) return t;
    }
    // The first object or pronoun that no relation word introduces.
    for (size_t k = 0; k < st.mentions.size(); ++k) {
        const auto& m = st.mentions[k];
        if (m.structural || st.is_viewpoint(int(k)) || is_introduced_anchor(st, int(k))) continue;
        if (m.pronoun) {
            const int t = resolve_pronoun(st, int(k), fallback);
            st.target_reason = "'one' refers to " + (t >= 0 ? st.mentions[size_t(t)].text : "nothing");
            if (t >= 0) return t;
            continue;
        }
        st.target_reason = "first object named";
        return int(k);
    }
    st.target_reason = fallback < 0                       ? "no object named"
                       : fallback == st.viewpoint_mention ? "only the viewed object is named"
                                                          : "first object named";
    return fallback;
}

// "the desk fan", "a guitar case", "the kitchen table chair": English puts the head of a noun compound
// last, so an object word right after the target's only says which one. Only the target's compound:
// "next to the oven hood" and "facing the coffee table ottoman" keep their words as the anchor and
// the viewpoint they were.
void take_compound_head(ParseState& st) {
    const int t = st.target_mention;
    if (t < 0 || size_t(t) + 1 >= st.mentions.size()) return;
    const Mention& head = st.mentions[size_t(t) + 1];
    const Mention& modifier = st.mentions[size_t(t)];
    if (head.begin != modifier.end || !st.is_object(head) || !st.is_object(modifier) || st.is_viewpoint(t) ||
        st.is_viewpoint(t + 1) || is_compound_tail_word(st.tokens[head.end - 1].stem))
        return;
    // A compound's modifier is singular: a plural one ends its own phrase, and the next noun starts a list.
    const Token& last = st.tokens[modifier.end - 1];
    if (last.text != last.stem && last.text.back() == 's' && !is_plural_only_noun(last.text)) return;
    st.target_reason += "; the last noun of '" + join_text(st.tokens, modifier.begin, head.end) + "'";
    st.mentions.erase(st.mentions.begin() + t);
    for (int* m : {&st.viewpoint_mention, &st.standing_mention})
        if (*m > t) --*m;
}

void choose_target_mention(ParseState& st) {
    st.target_mention = pick_target(st);
    // "the object is a lone chair", "the object referenced here is a couch": a generic word, then
    // the name. A detector may label things "object" too, so leaving the generic word as the target
    // would pick one of those.
    if (st.target_mention >= 0 && st.mentions[size_t(st.target_mention)].key == "object") {
        size_t e = st.mentions[size_t(st.target_mention)].end;
        for (size_t k = 0; k < 3 && e < st.tokens.size() && !st.tokens[e].is_punctuation() &&
                           !is_present_copula(st.word(e)) && st.mention_at(e) < 0;
             ++k)
            ++e;
        if (is_present_copula(st.word(e)))
            if (const int named = anchor_after(st, e + 1, 5);
                named >= 0 && st.is_object(st.mentions[size_t(named)])) {
                st.target_mention = named;
                st.target_reason = "named after 'the object is'";
            }
    }
    if (st.target_mention < 0 || st.names_scene_object(st.mentions[size_t(st.target_mention)])) return;
    // The phrase names nothing in this scene: another object named as a thing in its own right
    // ("the green box is the trash can") is the better guess; one named as a reference ("the printer
    // is on the desk") is not, the target is then more likely something the table calls otherwise.
    for (size_t k = 0; k < st.mentions.size(); ++k)
        if (st.is_object(st.mentions[k]) && !st.is_viewpoint(int(k)) && !is_introduced_anchor(st, int(k)) &&
            st.names_scene_object(st.mentions[k])) {
            st.target_reason =
                "'" + st.mentions[size_t(st.target_mention)].text + "' names nothing here; next object named";
            st.target_mention = int(k);
            return;
        }
}
} // namespace

void choose_target(ParseState& st) {
    choose_target_mention(st);
    take_compound_head(st);
}

} // namespace sg
