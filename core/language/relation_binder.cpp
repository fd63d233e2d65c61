// Turning relation words into relations of the target: find each one's anchor ("next to [the bed]"),
// resolve room words ("against the wall" -> near a wall, "in the corner" -> corner), notice reversal
// ("with a lamp on it"), negation ("not the one by the door") and ordinals ("second from the left").
#include "language/mentions.h"
#include "language/parse_state.h"
#include "language/vocabulary.h"

#include <algorithm>
#include <map>
#include <set>

namespace sg {

namespace {
using K = RelationKind;

std::string structural_name(const Mention& m) {
    const Vocabulary& v = Vocabulary::builtin();
    return m.concepts.empty() ? std::string() : v.concept_at(m.concepts[0]).name;
}

bool is_view_kind(K k) {
    return k == K::Left || k == K::Right || k == K::Front || k == K::Behind;
}

bool is_size_or_height_kind(K k) {
    return k == K::Largest || k == K::Smallest || k == K::Tallest || k == K::Shortest || k == K::Longest ||
           k == K::Highest || k == K::Lowest || is_view_kind(k);
}

class Binder {
  public:
    Binder(ParseState& st) : st_(st) {
        if (st.target_mention >= 0) target_ = &st.mentions[size_t(st.target_mention)];
    }

    std::vector<Relation> run() {
        collect_selectors();
        for (size_t k = 0; k < st_.triggers.size(); ++k)
            bind(st_.triggers[k]);
        bind_ordinal_from_anchor();
        std::vector<Relation> unique;
        for (const auto& r : out_) {
            const bool dup = std::any_of(unique.begin(), unique.end(), [&](const Relation& u) {
                return u.kind == r.kind && u.anchors == r.anchors && u.negated == r.negated &&
                       u.reversed == r.reversed;
            });
            if (!dup) unique.push_back(r);
        }
        return unique;
    }

  private:
    ParseState& st_;
    const Mention* target_ = nullptr;
    std::vector<Relation> out_;
    std::set<size_t> used_ordinals_;
    std::map<int, std::vector<K>> selectors_; // mention -> words that pick among its objects
    std::map<size_t, std::vector<K>> corner_sides_; // corner word -> "back", "left", ...
    std::set<size_t> consumed_;                      // side words already used by a corner

    [[nodiscard]] bool is_target(int m) const { return m >= 0 && &st_.mentions[size_t(m)] == target_; }
    [[nodiscard]] bool same_as_target(int m) const {
        if (m < 0 || !target_) return false;
        const auto& x = st_.mentions[size_t(m)];
        return x.pronoun || x.key == target_->key;
    }
    [[nodiscard]] std::string phrase_of(int m) const {
        const auto& x = st_.mentions[size_t(m)];
        return x.pronoun && target_ ? target_->text : x.text;
    }

    // A sentence describes the target unless its subject is another object ("the table is brown").
    [[nodiscard]] bool about_target(size_t token) const {
        if (!target_ || st_.same_sentence(token, target_->begin)) return true;
        for (size_t k = 0; k < st_.mentions.size(); ++k) {
            const auto& m = st_.mentions[k];
            if (!st_.same_sentence(m.begin, token) || m.begin > token) continue;
            if (!st_.is_object(m)) continue;
            if (same_as_target(int(k))) return true;
            bool introduced = false;
            for (const auto& t : st_.triggers)
                if (t.end <= m.begin && st_.same_sentence(t.begin, m.begin) &&
                    anchor_after(st_, t.end) == int(k))
                    introduced = true;
            return introduced; // first object of the sentence: its subject unless a relation introduces it
        }
        return true; // "it is next to ...", "there is ..."
    }

    // Token index of the negation governing a relation word at pos, or -1.
    [[nodiscard]] int negation_before(size_t pos, bool skip_weak_triggers) const {
        for (size_t n = 0, i = pos; i > 0 && n < 6; ++n) {
            --i;
            if (st_.tokens[i].is_punctuation() || !st_.same_sentence(i, pos)) return -1;
            if (is_negation_word(st_.word(i))) return int(i);
            if (const int t = st_.trigger_at(i); t >= 0) {
                const auto& tr = st_.triggers[size_t(t)];
                if (!(skip_weak_triggers && tr.kind == K::Near && tr.strength < 0.5f)) return -1;
            }
        }
        return -1;
    }
    [[nodiscard]] bool negated_before(size_t pos, bool skip_weak_triggers) const {
        return negation_before(pos, skip_weak_triggers) >= 0;
    }

    int ordinal_before(size_t pos) {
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
    [[nodiscard]] int previous_object(size_t pos) const {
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

    // "the chair near the big table": "big" describes the table, not the target.
    // Returns that object's mention, or -1.
    [[nodiscard]] int modified_object(const Trigger& t) const {
        for (size_t i = t.end; i < st_.tokens.size() && i < t.end + 3; ++i) {
            const int m = st_.mention_at(i);
            if (m >= 0) { // "a small hallway": a room takes its adjective too ("the left side" does not)
                const auto& x = st_.mentions[size_t(m)];
                const bool room = x.structural && structural_name(x) == "room";
                return (st_.is_object(x) || room) && !is_target(m) && !same_as_target(m) ? m : -1;
            }
            const std::string& w = st_.word(i);
            if (!is_color_word(w) && w != "wooden" && w != "wood" && w != "metal" && w != "dark" &&
                w != "light" && w != "hand" && w != "most")
                return -1;
        }
        return -1;
    }

    void collect_selectors() {
        for (const auto& t : st_.triggers)
            if (t.arity == Arity::Unary && is_size_or_height_kind(t.kind))
                if (const int m = modified_object(t); m >= 0 && st_.is_object(st_.mentions[size_t(m)]))
                    selectors_[m].push_back(t.kind);
        // "the back left corner": the side words also say which corner of the room.
        for (size_t k = 0; k < st_.triggers.size(); ++k) {
            if (st_.triggers[k].kind != K::Corner) continue;
            for (size_t j = k; j > 0;) {
                const Trigger& side = st_.triggers[--j];
                if (side.arity != Arity::Unary || !is_size_or_height_kind(side.kind) ||
                    side.end + 3 < st_.triggers[k].begin || !st_.same_sentence(side.begin, st_.triggers[k].begin))
                    break;
                corner_sides_[st_.triggers[k].begin].push_back(side.kind == K::Highest ? K::Behind
                                                               : side.kind == K::Lowest ? K::Front
                                                                                        : side.kind);
            }
        }
        // "facing left": which way an object faces, not where it is.
        static const std::set<std::string> kTurned = {"facing", "faces", "face", "pointing", "points", "turned"};
        for (const auto& t : st_.triggers)
            if ((t.kind == K::Left || t.kind == K::Right) && t.begin > 0 && kTurned.count(st_.word(t.begin - 1)))
                consumed_.insert(t.begin);
    }

    void add(K kind, std::vector<std::string> anchors, const Trigger& t, bool negated, bool reversed,
             int ordinal, float strength) {
        Relation r;
        r.kind = kind;
        r.anchors = std::move(anchors);
        r.negated = negated;
        r.reversed = reversed;
        r.ordinal = ordinal;
        r.strength = strength;
        r.text = join_text(st_.tokens, t.begin, t.end);
        // "not the one by the door" rules out one object; "not next to the door" is a property.
        if (const int n = negated ? negation_before(t.begin, true) : -1; n >= 0) {
            const std::string& after = st_.word(size_t(n) + 1);
            r.excludes_one =
                after == "the" || after == "a" || after == "one" || after == "that" || after == "those";
        }
        out_.push_back(std::move(r));
    }

    void bind_unary(K kind, const Trigger& t, bool negated, float strength) {
        K k = kind;
        if (kind == K::Closest) k = K::Front; // "the closest one": to the viewer
        if (kind == K::Farthest) k = K::Behind;
        if (kind == K::Near || kind == K::On || kind == K::Above || kind == K::Under || kind == K::Inside ||
            kind == K::Between || kind == K::Facing || kind == K::Opposite)
            return;
        add(k, {}, t, negated, false, ordinal_before(t.begin), strength);
    }

    // Room words as anchors become place relations.
    void bind_structural(const Trigger& t, const Mention& m, bool negated) {
        const std::string name = structural_name(m);
        const bool far = t.kind == K::Farthest || t.kind == K::Opposite;
        if (name == "wall") {
            if (is_view_kind(t.kind)) return bind_unary(t.kind, t, negated, t.strength);
            if (t.kind == K::Above || t.kind == K::Under || t.kind == K::Between) return;
            return add(K::NearWall, {}, t, negated != far, false, 0, t.kind == K::On ? 0.3f : t.strength);
        }
        if (name == "floor") {
            if (t.kind == K::Above || t.kind == K::Under) return;
            return add(far ? K::Highest : K::Lowest, {}, t, negated, false, 0, 0.6f);
        }
        if (name == "ceiling") return add(far ? K::Lowest : K::Highest, {}, t, negated, false, 0, 0.8f);
        if (name == "corner") return add(K::Corner, {}, t, negated != far, false, 0, t.strength);
        if (name == "entrance") return add(t.kind, {"door"}, t, negated, false, 0, t.strength);
        if (name == "middle") return; // the "middle" word itself decides what it is the middle of
        // room / side / end: "at the end of the table", "across the room from the door".
        const std::string& next = st_.word(m.end);
        if (next == "of" || next == "from") {
            const int a = anchor_after(st_, m.end + 1, 5);
            // "on the side of the table" is beside it, not on it.
            const bool beside = name == "side" && (t.kind == K::On || t.kind == K::Inside);
            if (a >= 0 && st_.is_object(st_.mentions[size_t(a)]) && !is_target(a))
                return add(beside ? K::Near : t.kind, {phrase_of(a)}, t, negated, false, 0, t.strength);
        }
        if (is_view_kind(t.kind) || t.kind == K::Closest || t.kind == K::Farthest)
            bind_unary(t.kind, t, negated, t.strength);
    }

    void bind_middle(const Trigger& t, bool negated) {
        if (st_.word(t.end) == "of") {
            const int a = anchor_after(st_, t.end + 1, 5);
            if (a >= 0) {
                const auto& m = st_.mentions[size_t(a)];
                if (m.structural && structural_name(m) == "room")
                    return add(t.kind == K::Corner ? K::Corner : K::RoomCenter, {}, t, negated, false, 0, 1);
                if (st_.is_object(m) && !same_as_target(a)) {
                    if (st_.word(m.end) == "and") {
                        const int b = anchor_after(st_, m.end + 1, 5);
                        if (b >= 0 && st_.is_object(st_.mentions[size_t(b)]))
                            return add(K::Between, {phrase_of(a), phrase_of(b)}, t, negated, false, 0, 1);
                    }
                    return add(K::Near, {phrase_of(a)}, t, negated, false, 0, 0.8f);
                }
            }
        }
        if (t.kind == K::Corner) {
            add(K::Corner, {}, t, negated, false, 0, t.strength);
            if (auto it = corner_sides_.find(t.begin); it != corner_sides_.end()) out_.back().anchor_selectors = it->second;
            return;
        }
        add(K::Middle, {}, t, negated, false, 0, t.strength);
    }

    [[nodiscard]] bool points_back(const Trigger& t) const {
        const std::string& next = st_.word(t.end);
        return next == "it" || next == "them" || next == "itself" || (next == "of" && st_.word(t.end + 1) == "it");
    }

    void bind(const Trigger& t) {
        // "the fridge is under it": a sentence about another object still says where the target is.
        if (st_.in_viewpoint[t.begin] || consumed_.count(t.begin) || (!about_target(t.begin) && !points_back(t)))
            return;
        const bool negated = negated_before(t.begin, false);
        if (t.kind == K::Middle || t.kind == K::Corner) return bind_middle(t, negated);

        if (t.arity == Arity::Unary) {
            if (is_size_or_height_kind(t.kind) && modified_object(t) >= 0) return;
            // "to its right", "with two tables in front": the other object is the subject.
            const std::string& before = t.begin > 0 ? st_.word(t.begin - 1) : std::string();
            if (is_view_kind(t.kind) && (before == "its" || before == "their")) {
                if (const int a = previous_object(t.begin); a >= 0)
                    return add(t.kind, {phrase_of(a)}, t, negated_before(st_.mentions[size_t(a)].begin, true),
                               true, 0, t.strength);
                // "to its right is a white board"
                if (const int a = anchor_after(st_, t.end + (st_.word(t.end) == "is" ? 1 : 0), 6);
                    a >= 0 && st_.is_object(st_.mentions[size_t(a)]) && !is_target(a))
                    return add(t.kind, {phrase_of(a)}, t, negated, true, 0, t.strength);
            }
            return bind_unary(t.kind, t, negated, t.strength);
        }

        const std::string& next = st_.word(t.end);
        if (next == "it" || next == "them" || next == "itself" ||
            (next == "of" && st_.word(t.end + 1) == "it")) {
            if (const int a = previous_object(t.begin); a >= 0) {
                add(t.kind, {phrase_of(a)}, t, negated_before(st_.mentions[size_t(a)].begin, true), true, 0,
                    t.strength);
                const size_t from = st_.mentions[size_t(a)].begin >= 4 ? st_.mentions[size_t(a)].begin - 4 : 0;
                out_.back().count = count_before(st_.mentions[size_t(a)].begin, from);
            }
            return;
        }
        if ((t.kind == K::Closest || t.kind == K::Farthest) && st_.trigger_at(t.end) >= 0 &&
            (st_.triggers[size_t(st_.trigger_at(t.end))].kind == K::Closest ||
             st_.triggers[size_t(st_.trigger_at(t.end))].kind == K::Farthest))
            return; // "farthest, away from the window": the next words carry the anchor
        int a = anchor_after(st_, t.end);
        if (a >= 0 && is_target(a)) {
            // "the closest chair to the door"
            const std::string& w = st_.word(st_.mentions[size_t(a)].end);
            a = (w == "to" || w == "from") ? anchor_after(st_, st_.mentions[size_t(a)].end + 1) : -1;
            if (a < 0) return bind_unary(t.kind, t, negated, t.strength);
        }
        if (a < 0) return bind_unary(t.kind, t, negated, t.strength);
        const Mention& m = st_.mentions[size_t(a)];
        if (m.structural) return bind_structural(t, m, negated);
        if (is_view_kind(t.kind) && same_as_target(a)) return bind_unary(t.kind, t, negated, t.strength);
        std::vector<std::string> anchors{phrase_of(a)};
        if (t.kind == K::Between && (st_.word(m.end) == "and" || st_.word(m.end) == "&")) {
            if (const int b = anchor_after(st_, m.end + 1, 5);
                b >= 0 && st_.is_object(st_.mentions[size_t(b)]))
                if (phrase_of(b) != anchors[0]) anchors.push_back(phrase_of(b));
        }
        add(t.kind, anchors, t, negated, false, ordinal_before(t.begin), t.strength);
        if (auto it = selectors_.find(a); it != selectors_.end() && anchors.size() == 1)
            out_.back().anchor_selectors = it->second;
        // Only possession counts ("with two monitors", "has no chairs"); "between the two beds" and
        // "closest to the two doors" just describe the anchors.
        if (!same_as_target(a) && t.kind == K::Near && t.strength < 0.5f)
            out_.back().count = count_before(st_.mentions[size_t(a)].begin, t.end);
    }

    // "with two monitors", "has no chairs", "the most chairs": how many anchors the relation wants.
    [[nodiscard]] int count_before(size_t mention_begin, size_t lower_bound) const {
        for (size_t i = mention_begin; i > lower_bound && i + 4 > mention_begin;) {
            --i;
            const std::string& w = st_.word(i);
            if (w == "no" || w == "zero") return 0;
            if (w == "most" || w == "more") return Relation::kMost;
            if (w == "fewest" || w == "fewer" || w == "least" || w == "less") return Relation::kFewest;
            static const char* const kNumbers[] = {"one", "two", "three", "four", "five", "six"};
            for (int n = 0; n < 6; ++n)
                if (w == kNumbers[n] || w == std::to_string(n + 1)) return n + 1;
            if (st_.trigger_at(i) >= 0 && i < mention_begin - 1) break;
        }
        return -1;
    }

    // "the third chair from the door": an ordinal that no direction word took, counted from an object.
    void bind_ordinal_from_anchor() {
        for (size_t i = 0; i < st_.tokens.size(); ++i) {
            const int v = ordinal_value(st_.word(i));
            if (v == 0 || used_ordinals_.count(i) || st_.in_viewpoint[i]) continue;
            for (size_t j = i + 1; j < st_.tokens.size() && j < i + 5; ++j) {
                if (st_.tokens[j].is_punctuation() || st_.trigger_at(j) >= 0) break;
                if (st_.word(j) != "from") continue;
                const int a = anchor_after(st_, j + 1, 4);
                if (a >= 0 && st_.is_object(st_.mentions[size_t(a)]) && !is_target(a)) {
                    Trigger t{i, j + 1, K::Closest, Arity::Binary, 1.0f, true};
                    add(K::Closest, {phrase_of(a)}, t, false, false, v, 1.0f);
                }
                break;
            }
        }
    }
};

void collect_attributes(const ParseState& st, TargetPhrase& target) {
    if (st.target_mention < 0) return;
    static const std::set<std::string> kShapes = {"round",     "circular", "square",      "rectangular",
                                                  "rectangle", "oval",     "cylindrical", "l"};
    const auto& m = st.mentions[size_t(st.target_mention)];
    auto take = [&](size_t i) {
        const std::string& w = st.word(i);
        if (is_color_word(w) &&
            std::find(target.colors.begin(), target.colors.end(), w) == target.colors.end())
            target.colors.push_back(w);
        if (kShapes.count(w) &&
            std::find(target.shapes.begin(), target.shapes.end(), w) == target.shapes.end())
            target.shapes.push_back(w);
    };
    for (size_t i = m.begin >= 4 ? m.begin - 4 : 0; i < m.begin; ++i)
        if (st.trigger_at(i) < 0 && st.mention_at(i) < 0) take(i);
    // "the chair is black", "which is white in color"
    for (size_t i = m.end; i + 1 < st.tokens.size() && i < m.end + 4; ++i)
        if ((st.word(i) == "is" || st.word(i) == "are") && st.same_sentence(i, m.begin)) take(i + 1);
    for (size_t i = 0; i + 1 < st.tokens.size(); ++i)
        if (is_negation_word(st.word(i)))
            for (size_t j = i + 1; j < st.tokens.size() && j < i + 4; ++j)
                if (is_color_word(st.word(j))) target.negated_colors.push_back(st.word(j));
}
} // namespace

std::vector<Relation> bind_relations(ParseState& st, TargetPhrase& target) {
    collect_attributes(st, target);
    return Binder(st).run();
}

} // namespace sg
