// Turning relation words into relations of the target: find each one's anchor ("next to [the bed]"),
// notice reversal ("with a lamp on it"), negation ("not the one by the door"), ordinals ("second
// from the left") and counts ("the table with two chairs").
#include "language/relation_binder.h"

#include "language/lexicon.h"
#include "language/mentions.h"

#include <algorithm>

namespace sg {

using namespace binder_detail;

std::vector<Relation> RelationBinder::run() {
    collect_selectors();
    for (size_t k = 0; k < st_.triggers.size(); ++k)
        bind(st_.triggers[k]);
    bind_ordinal_from_anchor();
    bind_isolation();
    bind_room_of_target();
    std::vector<Relation> unique;
    for (const auto& r : out_) {
        const auto dup = std::find_if(unique.begin(), unique.end(), [&](const Relation& u) {
            return u.kind == r.kind && u.anchors == r.anchors && u.negated == r.negated &&
                   u.reversed == r.reversed;
        });
        if (dup == unique.end()) {
            unique.push_back(r);
            continue;
        }
        // "at the table ... at the end": the repeat says which part of the table.
        dup->at_end = dup->at_end || r.at_end;
        dup->at_corner = dup->at_corner || r.at_corner;
    }
    if (unique.empty()) bind_named_objects(unique);
    return unique;
}

namespace {
// How much a named-but-unbound object counts as "near", against 1 for a relation word (dev split:
// 0.3, 0.6 and 1 score within one hit of each other).
constexpr float kNamedNearStrength = 0.6f;

// The word before token `i`, past articles and possessives ("from [its] desk").
const std::string& word_before(const ParseState& st, size_t i) {
    static const std::string none;
    while (i > 0) {
        const std::string& w = st.word(--i);
        if (!is_article(w) && !is_possessive(w)) return w;
    }
    return none;
}
} // namespace

void RelationBinder::bind_named_objects(std::vector<Relation>& relations) const {
    if (!target_) return;
    // A relation word whose anchor was not an object ("next to it"): the named objects are not its.
    if (std::any_of(st_.triggers.begin(), st_.triggers.end(),
                    [](const Trigger& t) { return t.arity == Arity::Binary; }))
        return;
    const Mention& target = *target_;
    for (size_t k = 0; k < st_.mentions.size(); ++k) {
        const Mention& m = st_.mentions[k];
        if (is_target(int(k)) || !st_.is_object(m) || st_.is_viewpoint(int(k)) ||
            (m.begin < st_.in_viewpoint.size() && st_.in_viewpoint[m.begin]) || m.key == target.key ||
            !st_.same_sentence(m.begin, target.begin) || !st_.names_scene_object(m))
            continue;
        if (word_before(st_, m.begin) == "from" || negated_before(m.begin, true)) continue;
        // Another name of the target itself: "the object is a door", "a sink basin", "the wardrobe
        // type cabinet" (one word or none between the two names).
        if (m.begin < target.begin && is_copula(st_.word(m.end))) continue;
        if ((m.begin >= target.end && m.begin <= target.end + 1) ||
            (m.end <= target.begin && m.end + 1 >= target.begin))
            continue;
        if (std::any_of(relations.begin(), relations.end(),
                        [&](const Relation& r) { return !r.anchors.empty() && r.anchors.front() == m.text; }))
            continue;
        relations.push_back({.kind = RelationKind::Near,
                             .anchors = {m.text},
                             .strength = kNamedNearStrength,
                             .text = "(named: " + m.text + ")"});
    }
}

// side words already used by a corner
bool RelationBinder::is_target(int m) const {
    return m >= 0 && &st_.mentions[size_t(m)] == target_;
}

bool RelationBinder::same_as_target(int m) const {
    if (m < 0 || !target_) return false;
    const auto& x = st_.mentions[size_t(m)];
    return x.pronoun || x.key == target_->key;
}

std::string RelationBinder::phrase_of(int m) const {
    const auto& x = st_.mentions[size_t(m)];
    return x.pronoun && target_ ? target_->text : x.text;
}

// A sentence describes the target unless its subject is another object ("the table is brown").
bool RelationBinder::about_target(size_t token) const {
    if (!target_ || st_.same_sentence(token, target_->begin)) return true;
    for (size_t k = 0; k < st_.mentions.size(); ++k) {
        const auto& m = st_.mentions[k];
        if (!st_.same_sentence(m.begin, token) || m.begin > token) continue;
        if (!st_.is_object(m)) continue;
        // "the office chair . the chair is next to ...": a sentence whose subject shares the target's
        // head noun goes on describing it.
        if (same_as_target(int(k)) || st_.tokens[m.end - 1].stem == st_.tokens[target_->end - 1].stem)
            return true;
        bool introduced = false;
        for (const auto& t : st_.triggers)
            if (t.end <= m.begin && st_.same_sentence(t.begin, m.begin) && anchor_after(st_, t.end) == int(k))
                introduced = true;
        return introduced; // first object of the sentence: its subject unless a relation introduces it
    }
    return true; // "it is next to ...", "there is ..."
}

// Token index of the negation governing a relation word at pos, or -1.
int RelationBinder::negation_before(size_t pos, bool skip_weak_triggers) const {
    for (size_t n = 0, i = pos; i > 0 && n < 6; ++n) {
        --i;
        if (st_.tokens[i].is_punctuation() || !st_.same_sentence(i, pos)) return -1;
        if (is_negation_word(st_.word(i))) return int(i);
        if (const int t = st_.trigger_at(i); t >= 0) {
            const auto& tr = st_.triggers[size_t(t)];
            // Looking back from an anchor: a possession word ("does not [have] a lamp") and the anchor's
            // own adjectives ("has no [tall] plant") stand between it and its negation.
            const bool weak = tr.kind == K::Near && tr.strength < 0.5f;
            const bool adjective =
                tr.arity == Arity::Unary && is_selector_kind(tr.kind) && modified_object(tr) >= 0;
            if (!(skip_weak_triggers && (weak || adjective))) return -1;
        }
    }
    return -1;
}

bool RelationBinder::negated_before(size_t pos, bool skip_weak_triggers) const {
    return negation_before(pos, skip_weak_triggers) >= 0;
}

int RelationBinder::ordinal_before(size_t pos) {
    for (size_t n = 0, i = pos; i > 0 && n < 5; ++n) {
        --i;
        if (st_.tokens[i].is_punctuation()) break;
        if (const int v = ordinal_value(st_.word(i)); v > 0) {
            used_ordinals_.insert(i);
            return v;
        }
    }
    return 0;
}

// The most recent object before pos in its sentence, other than the target ("with [a lamp] on it").
int RelationBinder::previous_object(size_t pos) const {
    int best = -1;
    for (size_t k = 0; k < st_.mentions.size(); ++k) {
        const auto& m = st_.mentions[k];
        if (m.end > pos || !st_.same_sentence(m.begin, pos) || !st_.is_object(m) || is_target(int(k)) ||
            st_.is_viewpoint(int(k)))
            continue;
        best = int(k);
    }
    return best;
}

void RelationBinder::add(const Trigger& t, Relation r) {
    r.text = join_text(st_.tokens, t.begin, t.end);
    // "not the one by the door" rules out one object; "not next to the door" is a property.
    if (const int n = r.negated ? negation_before(t.begin, true) : -1; n >= 0) {
        const std::string& after = st_.word(size_t(n) + 1);
        r.excludes_one = is_exclusion_opener(after);
    }
    out_.push_back(std::move(r));
}

void RelationBinder::bind_unary(K kind, const Trigger& t, bool negated, float strength) {
    // "closest to the mushroom", a thing no label knows: an anchor was meant, not the viewer.
    const std::string& last = st_.word(t.end - 1);
    const std::string& next = st_.word(t.end);
    const std::string& noun = next == "the" ? st_.word(t.end + 1) : next;
    if ((kind == K::Closest || kind == K::Farthest) && is_superlative_preposition(last) &&
        !is_viewer_word(noun))
        return;
    // "the closest one": to the viewer; "the one next to": nothing.
    if (const auto k = relation_spec(kind).without_anchor)
        add(t, {.kind = *k, .negated = negated, .ordinal = ordinal_before(t.begin), .strength = strength});
}

// A side word that places another object, not the target: "to it 's right is a chair", "to the left
// are two tables" (a sentence that opens with the side), "a desk with another monitor on the right".
// That object is the subject, so the relation is reversed; the index of its mention, or -1.
int RelationBinder::described_neighbour(const Trigger& t) const {
    const auto other = [&](int m) {
        return m >= 0 && st_.is_object(st_.mentions[size_t(m)]) && !is_target(m);
    };
    const bool opens = t.begin == 0 || !st_.same_sentence(t.begin - 1, t.begin) ||
                       st_.tokens[t.begin - 1].is_punctuation() || st_.word(t.begin - 1) == "and";
    const bool its = t.begin >= 2 && st_.word(t.begin - 2) == "it" && is_clitic_s(st_.word(t.begin - 1));
    const std::string& verb = st_.word(t.end);
    if ((opens || its) && is_present_copula(verb))
        if (const int a = anchor_after(st_, t.end + 1, 4); other(a)) return a;
    if (its)
        if (const int a = previous_object(t.begin); other(a)) return a;
    for (size_t k = 0; k < st_.mentions.size(); ++k) {
        const auto& m = st_.mentions[k];
        if (m.end != t.begin || !other(int(k))) continue;
        for (size_t i = m.begin, n = 0; i > 0 && n < 3; ++n)
            if (is_possession_word(st_.word(--i))) return int(k);
    }
    return -1;
}

int RelationBinder::object_after_pronoun(const Trigger& t) const {
    size_t p = t.end + (st_.word(t.end) == "of" ? 2 : 1);
    const std::string& verb = st_.word(p);
    if (is_present_copula(verb) || is_placement_verb(verb)) ++p;
    const int b = anchor_after(st_, p, 5);
    return b >= 0 && st_.is_object(st_.mentions[size_t(b)]) && !is_target(b) ? b : -1;
}

bool RelationBinder::points_back(const Trigger& t) const {
    const std::string& next = st_.word(t.end);
    return is_back_pronoun(next) || (next == "of" && st_.word(t.end + 1) == "it");
}

void RelationBinder::bind(const Trigger& t) {
    // "the fridge is under it": a sentence about another object still says where the target is.
    if (st_.in_viewpoint[t.begin] || consumed_.count(t.begin) || (!about_target(t.begin) && !points_back(t)))
        return;
    const bool negated = negated_before(t.begin, false) != t.negates;
    if (t.kind == K::Middle || t.kind == K::Corner) return bind_middle(t, negated);
    if (t.arity == Arity::Unary) return bind_unary_word(t, negated);
    if (points_back(t)) return bind_to_pronoun(t, negated);
    if (defers_to_next_superlative(t)) return;
    int a = anchor_or_shared(t);
    if (a >= 0 && names_the_target(t, a)) {
        // "the closest chair to the door"; "the furthest keyboard to the right" is the rightmost.
        const size_t after = st_.mentions[size_t(a)].end;
        const std::string& w = st_.word(after);
        a = is_superlative_preposition(w) ? anchor_after(st_, after + 1) : -1;
        if (a < 0) return bind_without_anchor(t, negated, after);
    }
    // "between two others", "between the other two": the target's own kind on either side.
    if (a < 0 && t.kind == K::Between && target_ && names_others(t.end))
        return add(
            t, {.kind = K::Between, .anchors = {target_->text}, .negated = negated, .strength = t.strength});
    if (a < 0) return bind_without_anchor(t, negated, t.end);
    const Mention& m = st_.mentions[size_t(a)];
    if (m.structural) return bind_structural(t, m, negated);
    // "behind the other pillows" is behind all of them, the backmost; "left of another chair" is left
    // of one of them, a relation to that chair.
    const Token& last = st_.tokens[m.end - 1];
    const bool group = last.text != last.stem && !last.text.empty() && last.text.back() == 's';
    if (is_view_kind(t.kind) && same_as_target(a) && group) return bind_unary(t.kind, t, negated, t.strength);
    bind_to_anchor(t, a, negated);
}

void RelationBinder::bind_unary_word(const Trigger& t, bool negated) {
    if (is_selector_kind(t.kind) && modified_object(t) >= 0) return;
    if (bind_possessive_side(t, negated) || bind_on_neighbour(t, negated) ||
        bind_depth_beside_side(t, negated))
        return;
    bind_unary(t.kind, t, negated, t.strength);
}

// "to its right", "with two tables in front": the other object is the subject.
bool RelationBinder::bind_possessive_side(const Trigger& t, bool negated) {
    const std::string& before = t.begin > 0 ? st_.word(t.begin - 1) : std::string();
    if (!is_view_kind(t.kind) || !is_object_possessive(before)) return false;
    if (const int a = previous_object(t.begin); a >= 0) {
        add(t, {.kind = t.kind,
                .anchors = {phrase_of(a)},
                .negated = negated_before(st_.mentions[size_t(a)].begin, true),
                .reversed = true,
                .strength = t.strength});
        return true;
    }
    // "to its right is a white board"
    if (const int a = anchor_after(st_, t.end + (st_.word(t.end) == "is" ? 1 : 0), 6);
        a >= 0 && st_.is_object(st_.mentions[size_t(a)]) && !is_target(a)) {
        add(t, {.kind = t.kind,
                .anchors = {phrase_of(a)},
                .negated = negated,
                .reversed = true,
                .strength = t.strength});
        return true;
    }
    return false;
}

// "a dresser with a television on top": the television is on the dresser; "to the right is a chair":
// the chair is right of the target.
bool RelationBinder::bind_on_neighbour(const Trigger& t, bool negated) {
    const bool on_top = t.kind == K::Highest && join_text(st_.tokens, t.begin, t.end) == "on top";
    if (!on_top && !is_view_kind(t.kind)) return false;
    const int a = described_neighbour(t);
    if (a < 0) return false;
    add(t, {.kind = on_top ? K::On : t.kind,
            .anchors = {phrase_of(a)},
            .negated = negated,
            .reversed = true,
            .strength = t.strength});
    return true;
}

// "at the front left of the table": the depth word shares the side's anchor.
bool RelationBinder::bind_depth_beside_side(const Trigger& t, bool negated) {
    if (t.kind != K::Front && t.kind != K::Behind) return false;
    const int n = st_.trigger_at(t.end); // "back - right": the tokenizer drops hyphens
    if (n < 0 || st_.triggers[size_t(n)].arity != Arity::Binary ||
        (st_.triggers[size_t(n)].kind != K::Left && st_.triggers[size_t(n)].kind != K::Right))
        return false;
    const int a = anchor_after(st_, st_.triggers[size_t(n)].end);
    if (a < 0 || !st_.is_object(st_.mentions[size_t(a)]) || is_target(a)) return false;
    add(t, {.kind = t.kind, .anchors = {phrase_of(a)}, .negated = negated, .strength = t.strength});
    return true;
}

// "next to it", "on top of them": the anchor is the object before ("in front of the table with
// magazines on it": "it" is the table, which has them), or the one named after ("in front of it is a
// long table": the table is the subject).
void RelationBinder::bind_to_pronoun(const Trigger& t, bool negated) {
    if (const int a = previous_object(t.begin); a >= 0) {
        if (st_.word(st_.mentions[size_t(a)].end) == "with") return;
        add(t, {.kind = t.kind,
                .anchors = {phrase_of(a)},
                .negated = negated_before(st_.mentions[size_t(a)].begin, true),
                .reversed = true,
                .strength = t.strength});
        const size_t from = st_.mentions[size_t(a)].begin >= 4 ? st_.mentions[size_t(a)].begin - 4 : 0;
        out_.back().count = count_before(st_.mentions[size_t(a)].begin, from);
    } else if (const int b = object_after_pronoun(t); b >= 0) {
        add(t, {.kind = t.kind,
                .anchors = {phrase_of(b)},
                .negated = negated,
                .reversed = true,
                .strength = t.strength});
    }
}

// "farthest, away from the window": the next words carry the anchor.
bool RelationBinder::defers_to_next_superlative(const Trigger& t) const {
    const auto distance = [](K k) { return k == K::Closest || k == K::Farthest; };
    const int n = st_.trigger_at(t.end);
    return distance(t.kind) && n >= 0 && distance(st_.triggers[size_t(n)].kind);
}

// The anchor after the relation word; "behind and to the left of the couch": both relations take the
// couch.
int RelationBinder::anchor_or_shared(const Trigger& t) const {
    if (const int a = anchor_after(st_, t.end); a >= 0) return a;
    size_t i = t.end + (st_.word(t.end) == "," ? 1 : 0);
    if (st_.word(i) != "and") return -1;
    ++i;
    while (i < st_.tokens.size() && i < t.end + 5 && st_.trigger_at(i) < 0 && st_.mention_at(i) < 0 &&
           !st_.tokens[i].is_punctuation())
        ++i; // "and partially to the left of"
    if (const int n = st_.trigger_at(i);
        n >= 0 && st_.triggers[size_t(n)].begin == i && st_.triggers[size_t(n)].arity == Arity::Binary)
        return anchor_after(st_, st_.triggers[size_t(n)].end);
    return -1;
}

// Is the mention after the relation word the target itself ("the closest chair to the door"), or a
// bare superlative's "one" ("the closest one to the door"), which is the target's kind?
bool RelationBinder::names_the_target(const Trigger& t, int a) const {
    if (is_target(a)) return true;
    const std::string& last_word = st_.word(t.end - 1);
    return (t.kind == K::Closest || t.kind == K::Farthest) && st_.mentions[size_t(a)].pronoun &&
           !is_superlative_preposition(last_word);
}

// No anchor: "the furthest to the right", "the furthest left picture": the side word says which way;
// otherwise the word is read on its own ("the closest one").
void RelationBinder::bind_without_anchor(const Trigger& t, bool negated, size_t after) {
    if (t.kind == K::Farthest && side_follows(after)) return;
    bind_unary(t.kind, t, negated, t.strength);
}

void RelationBinder::bind_to_anchor(const Trigger& t, int a, bool negated) {
    const Mention& m = st_.mentions[size_t(a)];
    std::vector<std::string> anchors{phrase_of(a)};
    if (t.kind == K::Between && is_and_word(st_.word(m.end))) {
        const int b = anchor_after(st_, m.end + 1, 5);
        if (b >= 0 && st_.mentions[size_t(b)].structural &&
            structural_name(st_.mentions[size_t(b)]) == "wall")
            return add_between_object_and_wall(t, anchors[0], negated);
        if (b >= 0 && st_.is_object(st_.mentions[size_t(b)]) && phrase_of(b) != anchors[0])
            anchors.push_back(phrase_of(b));
    }
    // "the pillow farthest to the foot of the bed" is the one furthest towards it: the closest.
    const K kind = t.kind == K::Farthest && goes_towards(t) ? K::Closest : t.kind;
    add(t, {.kind = kind,
            .anchors = anchors,
            .negated = negated,
            .ordinal = ordinal_before(t.begin),
            .strength = t.strength});
    // "at the head of the table": the words between the relation and its anchor name an end.
    out_.back().at_end = t.kind == K::Near && names_an_end(t.end, m.begin);
    if (auto it = selectors_.find(a); it != selectors_.end() && anchors.size() == 1)
        out_.back().anchor_selectors = it->second;
    // Only possession counts ("with two monitors", "has no chairs"); "between the two beds" and
    // "closest to the two doors" just describe the anchors.
    if (!same_as_target(a) && t.kind == K::Near && t.strength < 0.5f)
        out_.back().count = count_before(st_.mentions[size_t(a)].begin, t.end);
    if (t.kind != K::Between) bind_conjoined_anchor(t, m, kind, anchors[0], negated);
}

// "next to the door and the dresser": near both, not only the first.
void RelationBinder::bind_conjoined_anchor(const Trigger& t, const Mention& first, K kind,
                                           const std::string& first_phrase, bool negated) {
    if (st_.word(first.end) != "and") return;
    const int b = anchor_after(st_, first.end + 1, 4);
    if (b < 0 || is_target(b) || same_as_target(b)) return;
    const Mention& mb = st_.mentions[size_t(b)];
    const std::string& after = st_.word(mb.end);
    const bool new_clause = is_copula(after);
    const bool counted = count_before(mb.begin, first.end + 1) >= 0; // "five chairs and no plant"
    if (st_.is_object(mb) && !mb.structural && !new_clause && !counted && phrase_of(b) != first_phrase)
        add(t, {.kind = kind, .anchors = {phrase_of(b)}, .negated = negated, .strength = t.strength});
}

bool RelationBinder::names_others(size_t begin) const {
    for (size_t i = begin; i < begin + 4 && i < st_.tokens.size(); ++i) {
        if (st_.tokens[i].is_punctuation()) return false;
        const std::string& w = st_.word(i);
        const std::string& next = st_.word(i + 1);
        if (w == "others" || (w == "other" && (next == "two" || next == "ones"))) return true;
    }
    return false;
}

bool RelationBinder::side_follows(size_t pos) const {
    // Right after it: in "the farthest tower under the left desk" the side word is the desk's.
    const int s = st_.trigger_at(pos);
    return s >= 0 && (st_.triggers[size_t(s)].kind == K::Left || st_.triggers[size_t(s)].kind == K::Right);
}

bool RelationBinder::goes_towards(const Trigger& t) const {
    return is_toward_word(st_.word(t.end));
}

bool RelationBinder::names_an_end(size_t begin, size_t end) const {
    for (size_t i = begin; i < end && i < st_.tokens.size(); ++i)
        if (is_end_word(st_.word(i))) return true;
    return false;
}

// "with two monitors", "has no chairs", "the most chairs": how many anchors the relation wants.
int RelationBinder::count_before(size_t mention_begin, size_t lower_bound) const {
    for (size_t i = mention_begin; i > lower_bound && i + 4 > mention_begin;) {
        --i;
        if (const int n = count_value(st_.word(i)); n >= 0) return n;
        if (st_.trigger_at(i) >= 0 && i < mention_begin - 1) break;
    }
    return -1;
}

std::vector<Relation> bind_relations(ParseState& st, TargetPhrase& target) {
    collect_target_attributes(st, target);
    return RelationBinder(st).run();
}

} // namespace sg
