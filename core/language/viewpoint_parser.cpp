// Finding the speaker's assumed viewpoint: "facing the bed, ...", "if you look at the tv ...",
// "with your back to the door ...", "when you enter the room ...". The view-dependent relations of
// the query are judged from there.
#include "language/parse_state.h"

#include <set>
#include <sstream>

namespace sg {

namespace {
struct Cue {
    std::vector<std::string> words;
    ViewpointKind kind;
};

std::vector<Cue> build_cues() {
    const std::pair<const char*, ViewpointKind> rows[] = {
        {"facing", ViewpointKind::Facing},
        {"face", ViewpointKind::Facing},
        {"faced", ViewpointKind::Facing},
        {"facing towards", ViewpointKind::Facing},
        {"facing toward", ViewpointKind::Facing},
        {"looking at", ViewpointKind::Facing},
        {"look at", ViewpointKind::Facing},
        {"looking toward", ViewpointKind::Facing},
        {"looking towards", ViewpointKind::Facing},
        {"look toward", ViewpointKind::Facing},
        {"look towards", ViewpointKind::Facing},
        {"looking into", ViewpointKind::Facing},
        {"staring at", ViewpointKind::Facing},
        {"looking in the direction of", ViewpointKind::Facing},
        {"viewing", ViewpointKind::Facing},
        {"standing at", ViewpointKind::StandingAt},
        {"standing in", ViewpointKind::StandingAt},
        {"standing by", ViewpointKind::StandingAt},
        {"standing near", ViewpointKind::StandingAt},
        {"standing next to", ViewpointKind::StandingAt},
        {"standing in front of", ViewpointKind::StandingAt},
        {"stand at", ViewpointKind::StandingAt},
        {"stand in", ViewpointKind::StandingAt},
        {"stand by", ViewpointKind::StandingAt},
        {"stand in front of", ViewpointKind::StandingAt},
        {"with your back to", ViewpointKind::StandingAt},
        {"with your back against", ViewpointKind::StandingAt},
        {"your back to", ViewpointKind::StandingAt},
        {"your back against", ViewpointKind::StandingAt},
        {"back is to", ViewpointKind::StandingAt},
        {"entering", ViewpointKind::StandingAt},
        {"enter", ViewpointKind::StandingAt},
        {"walk in", ViewpointKind::StandingAt},
        {"walking in", ViewpointKind::StandingAt},
        {"walk into", ViewpointKind::StandingAt},
        {"walking into", ViewpointKind::StandingAt},
        {"come in", ViewpointKind::StandingAt},
        {"coming in", ViewpointKind::StandingAt},
        {"walk through", ViewpointKind::StandingAt},
        {"walking through", ViewpointKind::StandingAt},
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

// A cue opens a viewpoint clause when it starts a sentence or follows "when", "if you are", ...;
// "the chair facing the window" is a relation of the chair instead.
bool opens_clause(const ParseState& st, size_t i) {
    static const std::set<std::string> kOpeners = {"when",  "while", "if",       "as",    "are",     "you",
                                                   "and",   "then",  "standing", "stand", "sitting", "we",
                                                   "i",     "am",    "now",      "again", "first",   "before",
                                                   "after", "youre", "once",     "from",  "just",    "be"};
    if (i == 0 || st.tokens[i - 1].is_punctuation() || !st.same_sentence(i - 1, i)) return true;
    if (kOpeners.count(st.word(i - 1))) return true;
    for (const auto& m : st.mentions)
        if (m.end <= i && st.same_sentence(m.begin, i) && st.is_object(m)) return false;
    return true;
}

bool matches(const ParseState& st, size_t i, const Cue& c) {
    if (i + c.words.size() > st.tokens.size()) return false;
    for (size_t k = 0; k < c.words.size(); ++k)
        if (st.word(i + k) != c.words[k]) return false;
    return true;
}
} // namespace

void detect_viewpoint(ParseState& st) {
    static const std::vector<Cue> cues = build_cues();
    for (size_t i = 0; i < st.tokens.size(); ++i) {
        const Cue* best = nullptr;
        for (const auto& c : cues)
            if (matches(st, i, c) && (!best || c.words.size() > best->words.size())) best = &c;
        if (!best || !opens_clause(st, i)) continue;
        const size_t cue_end = i + best->words.size();
        // The anchor: the next object, looking past "the foot of", "the middle of the room", ...
        int anchor = -1;
        bool from_its_end = false;
        for (size_t j = cue_end; j < st.tokens.size() && j < cue_end + 8 && st.same_sentence(i, j); ++j) {
            const std::string& w = st.word(j);
            if (w == "foot" || w == "end" || w == "head" || w == "side") from_its_end = true;
            const int m = st.mention_at(j);
            if (m >= 0 && st.is_object(st.mentions[size_t(m)])) {
                anchor = m;
                break;
            }
            if (m >= 0 && st.mentions[size_t(m)].structural) continue;
            if (st.tokens[j].is_punctuation() || w == "and" || w == "it" || w == "is") break;
        }
        ViewpointKind kind = best->kind;
        if (kind == ViewpointKind::StandingAt && from_its_end) kind = ViewpointKind::Facing;
        const std::string& last = best->words.back();
        const bool entering =
            best->words[0].rfind("ent", 0) == 0 ||
            (best->words.size() == 2 && (last == "in" || last == "into" || last == "through"));
        if (anchor < 0 && !(entering && kind == ViewpointKind::StandingAt)) continue;
        const size_t end = anchor >= 0 ? st.mentions[size_t(anchor)].end : cue_end;
        for (size_t j = i; j < end; ++j)
            st.in_viewpoint[j] = true;
        st.viewpoint.kind = kind;
        st.viewpoint.anchor = anchor >= 0 ? st.mentions[size_t(anchor)].text : "door";
        st.viewpoint.text = join_text(st.tokens, i, end);
        st.viewpoint_mention = anchor;
        return; // the first viewpoint decides; a later "look at the X" names the target instead
    }
}

} // namespace sg
