#pragma once
// The relation binder of the offline parser: turns each relation word into a relation of the target,
// with its anchor, negation, reversal, ordinal, count and anchor selectors. Internal to core/language.
#include "language/parse_state.h"
#include "language/vocabulary.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace sg {

namespace binder_detail {
using K = RelationKind;

inline std::string structural_name(const Mention& m) {
    return m.concepts.empty() ? std::string() : Vocabulary::builtin().concept_at(m.concepts[0]).name;
}
} // namespace binder_detail

class RelationBinder {
  public:
    using K = RelationKind;
    explicit RelationBinder(ParseState& st) : st_(st) {
        if (st.target_mention >= 0) target_ = &st.mentions[size_t(st.target_mention)];
    }
    std::vector<Relation> run(); // the relations, duplicates removed

  private:
    ParseState& st_;
    const Mention* target_ = nullptr;
    std::vector<Relation> out_;
    std::set<size_t> used_ordinals_;
    std::map<int, std::vector<K>> selectors_;       // mention -> words that pick among its objects
    std::map<size_t, std::vector<K>> corner_sides_; // corner word -> "back", "left", ...
    std::set<size_t> consumed_;                     // side words that are not relations of their own

    [[nodiscard]] bool is_target(int m) const;
    [[nodiscard]] bool same_as_target(int m) const;
    [[nodiscard]] std::string phrase_of(int m) const;
    // A sentence describes the target unless its subject is another object ("the table is brown").
    [[nodiscard]] bool about_target(size_t token) const;
    // Token index of the negation governing a relation word at pos, or -1.
    [[nodiscard]] int negation_before(size_t pos, bool skip_weak_triggers) const;
    [[nodiscard]] bool negated_before(size_t pos, bool skip_weak_triggers) const;
    int ordinal_before(size_t pos);
    // The most recent object before pos in its sentence, other than the target ("with [a lamp] on it").
    [[nodiscard]] int previous_object(size_t pos) const;
    // "the chair near the big table": "big" describes the table, not the target.
    // Returns that object's mention, or -1.
    [[nodiscard]] int modified_object(const Trigger& t) const;
    void collect_selectors();
    // The relation `t` reads as (kind, anchors, negation, ...: designated fields), with its words and
    // whether its negation rules out one object worked out here.
    void add(const Trigger& t, Relation r);
    void bind_unary(K kind, const Trigger& t, bool negated, float strength);
    // Room words as anchors become place relations.
    void bind_structural(const Trigger& t, const Mention& m, bool negated);
    // "between the cabinet and the wall" (either order): by the object and against the wall.
    void add_between_object_and_wall(const Trigger& t, const std::string& object, bool negated);
    void bind_middle(const Trigger& t, bool negated);
    [[nodiscard]] bool points_back(const Trigger& t) const;
    // "to the left of it is [a blue chair]": the object named after the pronoun, or -1.
    [[nodiscard]] int object_after_pronoun(const Trigger& t) const;
    [[nodiscard]] int described_neighbour(const Trigger& t) const; // "to the right is a chair"
    // One relation word: its anchor, or a reading without one. The steps below, in the order bind
    // tries them.
    void bind(const Trigger& t);
    void bind_unary_word(const Trigger& t, bool negated);
    bool bind_possessive_side(const Trigger& t, bool negated);             // "to its right"
    bool bind_on_neighbour(const Trigger& t, bool negated);                // "with a television on top"
    bool bind_depth_beside_side(const Trigger& t, bool negated);           // "the front left of the table"
    void bind_to_pronoun(const Trigger& t, bool negated);                  // "next to it"
    [[nodiscard]] bool defers_to_next_superlative(const Trigger& t) const; // "farthest, away from"
    [[nodiscard]] int anchor_or_shared(const Trigger& t) const; // "behind and to the left of the couch"
    [[nodiscard]] bool names_the_target(const Trigger& t, int mention) const;
    void bind_without_anchor(const Trigger& t, bool negated, size_t after);
    void bind_to_anchor(const Trigger& t, int mention, bool negated);
    void bind_conjoined_anchor(const Trigger& t, const Mention& first, K kind,
                               const std::string& first_phrase,
                               bool negated);                        // "next to the door and the dresser"
    [[nodiscard]] bool names_an_end(size_t begin, size_t end) const; // "the end / head / foot of"
    [[nodiscard]] bool names_others(size_t begin) const;             // "two others", "the other two"
    [[nodiscard]] bool goes_towards(const Trigger& t) const;         // "farthest [to / towards] the bed"
    [[nodiscard]] bool side_follows(size_t pos) const;               // "furthest [to the right]"
    // "with two monitors", "has no chairs", "the most chairs": how many anchors the relation wants.
    [[nodiscard]] int count_before(size_t mention_begin, size_t lower_bound) const;
    // "the third chair from the door": an ordinal that no direction word took, counted from an object.
    void bind_ordinal_from_anchor();
    void bind_isolation();
    void bind_room_of_target();
    // A description that names another object but no relation word binds it ("the kitchen cabinet holds
    // the sink", "the couch that a woman is sitting on"): the target is most likely by that object, a
    // weak "near". Not an object named as a source ("pulled out from its desk"), after a negation ("do
    // not choose the sofas"), or the viewpoint's. Only when no other relation was found.
    void bind_named_objects(std::vector<Relation>& relations) const;
};

} // namespace sg
