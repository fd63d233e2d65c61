// Finding the speaker's assumed viewpoint: "facing the bed, ...", "if you look at the tv ...",
// "with your back to the door ...", "when you enter the room ...", "standing on the rug facing the
// doors ...". The view-dependent relations of the query are judged from there.
#include "language/lexicon.h"
#include "language/parse_state.h"
#include "language/vocabulary.h"

#include <sstream>

namespace sg {

namespace {
enum class CueKind { Facing, StandingAt, FromStart };

struct Cue {
    std::vector<std::string> words;
    CueKind kind;
};

std::vector<Cue> build_cues() {
    using C = CueKind;
    const std::pair<const char*, CueKind> rows[] = {
        {"facing", C::Facing},
        {"face", C::Facing},
        {"faced", C::Facing},
        {"facing towards", C::Facing},
        {"facing toward", C::Facing},
        {"looking at", C::Facing},
        {"look at", C::Facing},
        {"looking toward", C::Facing},
        {"looking towards", C::Facing},
        {"look toward", C::Facing},
        {"look towards", C::Facing},
        {"looking into", C::Facing},
        {"staring at", C::Facing},
        {"looking directly at", C::Facing},
        {"look directly at", C::Facing},
        {"looking straight at", C::Facing},
        {"directly facing", C::Facing},
        {"facing directly", C::Facing},
        {"looking straight on at", C::Facing},
        {"looking in the direction of", C::Facing},
        {"viewing", C::Facing},
        {"at the foot of", C::Facing},
        {"from the foot of", C::Facing},
        {"standing at", C::StandingAt},
        {"standing in", C::StandingAt},
        {"standing by", C::StandingAt},
        {"standing on", C::StandingAt},
        {"standing near", C::StandingAt},
        {"standing next to", C::StandingAt},
        {"standing in front of", C::StandingAt},
        {"stand at", C::StandingAt},
        {"stand in", C::StandingAt},
        {"stand on", C::StandingAt},
        {"stand by", C::StandingAt},
        {"stand in front of", C::StandingAt},
        {"sitting on", C::StandingAt},
        {"sitting at", C::StandingAt},
        {"sitting in", C::StandingAt},
        {"sit on", C::StandingAt},
        {"sit at", C::StandingAt},
        {"sit in", C::StandingAt},
        {"sat on", C::StandingAt},
        {"sat at", C::StandingAt},
        {"sat in", C::StandingAt},
        {"lying on", C::StandingAt},
        {"laying on", C::StandingAt},
        {"with your back to", C::StandingAt},
        {"with your back against", C::StandingAt},
        {"your back to", C::StandingAt},
        {"your back against", C::StandingAt},
        {"back is to", C::StandingAt},
        {"entering", C::StandingAt},
        {"enter", C::StandingAt},
        {"walk in", C::StandingAt},
        {"walking in", C::StandingAt},
        {"walk into", C::StandingAt},
        {"walking into", C::StandingAt},
        {"come in", C::StandingAt},
        {"coming in", C::StandingAt},
        {"walk through", C::StandingAt},
        {"walking through", C::StandingAt},
        {"looking from", C::StandingAt},
        {"look from", C::StandingAt},
        {"looking in from", C::StandingAt},
        {"look in from", C::StandingAt},
        {"looking out from", C::StandingAt},
        {"viewed from", C::StandingAt},
        {"seen from", C::StandingAt},
        {"from", C::FromStart},
    };
    std::vector<Cue> out;
    for (const auto& [text, kind] : rows) {
        std::istringstream in(text);
        Cue c{{}, kind};
        for (std::string w; in >> w;)
            c.words.push_back(w);
        out.push_back(c);
    }
    return out;
}

bool starts_sentence(const ParseState& st, size_t i) {
    return i == 0 || st.tokens[i - 1].is_punctuation() || !st.same_sentence(i - 1, i);
}

// "it is facing the table", "that faces the door": the described object faces something; no viewer.
bool describes_the_target(const ParseState& st, size_t i) {
    const std::string& prev = st.word(i - 1);
    if (is_facing_subject(prev)) return true; // "that faces", "its facing"
    const std::string& subject = i > 1 ? st.word(i - 2) : std::string();
    return (is_present_copula(prev) || is_clitic_s(prev)) &&
           (is_facing_subject(subject) || subject == "this"); // "this is facing"
}

// A cue opens a viewpoint clause when it starts a sentence or follows "when", "if you are", ...;
// "the chair facing the window" is a relation of the chair instead.
bool opens_clause(const ParseState& st, size_t i) {
    if (i > 0 && describes_the_target(st, i)) return false;
    if (starts_sentence(st, i) || opens_viewpoint_clause(st.word(i - 1)) || st.in_viewpoint[i - 1])
        return true;
    for (const auto& m : st.mentions)
        if (m.end <= i && st.same_sentence(m.begin, i) && st.is_object(m)) return false;
    return true;
}

bool is_part_word(const Mention& m) {
    return !m.concepts.empty() && Vocabulary::builtin().concept_at(m.concepts[0]).name == "side";
}

bool matches(const ParseState& st, size_t i, const Cue& c) {
    if (i + c.words.size() > st.tokens.size()) return false;
    for (size_t k = 0; k < c.words.size(); ++k)
        if (st.word(i + k) != c.words[k]) return false;
    return true;
}

// The object the cue is about, looking past "the foot of", "the wall of", "the middle of the room".
// Returns -1 for none; sets `part_of` when the viewer is at a part of it ("the foot of the bed").
int cue_anchor(const ParseState& st, size_t i, size_t cue_end, bool& part_of, size_t& end) {
    end = cue_end;
    bool determined = false;
    for (size_t j = cue_end; j < st.tokens.size() && j < cue_end + 8 && st.same_sentence(i, j); ++j) {
        const std::string& w = st.word(j);
        // "facing the mural the third chair": a second noun phrase starts; the mural is not in the scene.
        if (is_article(w)) {
            if (determined && st.word(j - 1) != "of") break;
            determined = true;
        }
        if (is_end_word(w)) part_of = true;
        const int m = st.mention_at(j);
        if (m >= 0 && st.is_object(st.mentions[size_t(m)])) {
            end = st.mentions[size_t(m)].end;
            return m;
        }
        if (m >= 0 && st.mentions[size_t(m)].structural) {
            const auto& sm = st.mentions[size_t(m)];
            end = sm.end;
            if (is_part_word(sm)) part_of = true;
            // "facing the wall": a part of the room, no object; "the wall of bookshelves": go on.
            if (!is_part_word(sm) && st.word(sm.end) != "of") return -1;
            j = sm.end - 1;
            continue;
        }
        if (st.tokens[j].is_punctuation() || is_anchor_barrier(w) || is_instruction_verb(w)) break;
        if (const int t = st.trigger_at(j);
            t >= 0 && st.triggers[size_t(t)].arity == Arity::Binary && !is_cue_preposition(w))
            break;
    }
    return -1;
}
} // namespace

void detect_viewpoint(ParseState& st) {
    static const std::vector<Cue> cues = build_cues();
    bool have_facing = false, have_standing = false;
    for (size_t i = 0; i < st.tokens.size(); ++i) {
        const Cue* best = nullptr;
        for (const auto& c : cues)
            if (matches(st, i, c) && (!best || c.words.size() > best->words.size())) best = &c;
        if (!best || st.in_viewpoint[i]) continue;
        if (best->kind == CueKind::FromStart ? !starts_sentence(st, i) : !opens_clause(st, i)) continue;
        const size_t cue_end = i + best->words.size();
        bool part_of = false;
        size_t end = cue_end;
        const int anchor = cue_anchor(st, i, cue_end, part_of, end);
        bool facing = best->kind == CueKind::Facing;
        // Standing at the foot of the bed, one faces the bed.
        if (best->kind != CueKind::Facing && part_of) facing = true;
        const std::string& first = best->words[0];
        const std::string& last = best->words.back();
        const bool entering =
            first.rfind("ent", 0) == 0 || (best->words.size() == 2 && is_entry_particle(last));
        if (anchor < 0 && !(entering && !facing)) {
            if (facing && end > cue_end) { // faced a wall: no object, but those words are not the target's
                for (size_t j = i; j < end; ++j)
                    st.in_viewpoint[j] = true;
            }
            continue;
        }
        if (facing ? have_facing : have_standing) continue; // a later "look at the X" names the target
        // "facing the table with monitors on it": what the faced thing has is part of the viewpoint.
        if (anchor >= 0 && st.word(end) == "with")
            for (size_t j = end + 1; j < st.tokens.size() && j < end + 6 && st.same_sentence(i, j); ++j)
                if (st.word(j) == "it" || st.word(j) == "top") {
                    end = j + 1;
                    break;
                }
        for (size_t j = i; j < end; ++j)
            st.in_viewpoint[j] = true;
        const std::string phrase = anchor >= 0 ? st.mentions[size_t(anchor)].text : "door";
        if (facing) {
            have_facing = true;
            st.viewpoint.facing = phrase;
            if (st.viewpoint_mention >= 0 && st.standing_mention < 0)
                st.standing_mention = st.viewpoint_mention;
            st.viewpoint_mention = anchor;
        } else {
            have_standing = true;
            st.viewpoint.standing_at = phrase;
            if (st.viewpoint_mention < 0)
                st.viewpoint_mention = anchor;
            else
                st.standing_mention = anchor;
        }
        // "looking at the window from the door": the viewer stands at the door.
        if (facing && !have_standing && st.word(end) == "from") {
            bool part = false;
            size_t from_end = end + 1;
            const int at = cue_anchor(st, end, end + 1, part, from_end);
            if (at >= 0) {
                have_standing = true;
                st.viewpoint.standing_at = st.mentions[size_t(at)].text;
                st.standing_mention = at;
                for (size_t j = end; j < from_end; ++j)
                    st.in_viewpoint[j] = true;
                end = from_end;
            }
        }
        st.viewpoint.text += (st.viewpoint.text.empty() ? "" : " / ") + join_text(st.tokens, i, end);
    }
}

} // namespace sg
