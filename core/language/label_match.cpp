#include "language/label_match.h"

#include "language/mentions.h"
#include "language/stemmer.h"
#include "language/vocabulary.h"

#include <algorithm>

namespace sg {

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        // A swap of two neighbours ("chiar") is one typo, not two.
        if (i > 1)
            for (size_t j = 2; j <= b.size(); ++j)
                if (a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                    cur[j] = std::min(cur[j], before[j - 2] + 1);
        before = prev;
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

bool one_typo_apart(const std::string& a, const std::string& b) {
    const size_t n = std::min(a.size(), b.size());
    if (n < 5) return false;
    return edit_distance(a, b) <= (n >= 9 ? 2u : 1u);
}

// The head of the phrase: its longest object mention, the first of equals.
const Mention* head_mention(const std::vector<Mention>& mentions) {
    const Mention* best = nullptr;
    for (const auto& m : mentions) {
        if (m.pronoun) continue;
        if (!best || (best->structural && !m.structural) ||
            (best->structural == m.structural && m.end - m.begin > best->end - best->begin))
            best = &m;
    }
    return best;
}

float concept_score(const std::vector<int>& phrase_concepts, const std::vector<int>& label_concepts,
                    bool label_exact) {
    const Vocabulary& v = Vocabulary::builtin();
    float best = 0.0f;
    for (int m : phrase_concepts)
        for (int l : label_concepts) {
            float s = 0.0f;
            // A label known only by its suffix ("open kitchen cabinet") is a kind of that suffix.
            const int extra = label_exact ? 0 : 1;
            if (m == l)
                s = label_exact ? 0.9f : 0.8f;
            else if (int d = v.ancestor_distance(m, l); d > 0)
                s = 0.8f - 0.05f * float(d - 1 + extra);
            else if (int u = v.ancestor_distance(l, m); u > 0)
                s = 0.65f - 0.05f * float(u - 1);
            else if (v.related(m, l))
                s = 0.55f;
            best = std::max(best, s);
        }
    return best;
}
// When no label names the phrase, the nearest ones instead of every object: a sibling concept
// ("blackboard" for a scene whose boards are all labelled "whiteboard") or a label whose last word is
// the phrase ("trash can" for "the can"). A detector's labels are one guess among close classes
// (Nr3D's predicted table: 171 queries matched no label and 31 of them were right, picking among all
// objects). Only a fallback: where a label matches, these would compete with it.
std::vector<LabelScore> fallback_labels(const std::string& head_key, const std::vector<int>& head_concepts,
                                        const std::vector<std::string>& scene_labels) {
    const Vocabulary& v = Vocabulary::builtin();
    std::vector<LabelScore> out;
    for (const auto& label : scene_labels) {
        const std::string stemmed = stem_phrase(label);
        bool sibling = false;
        for (int l : v.find_with_suffix(stemmed, nullptr))
            for (int m : head_concepts) {
                const std::string& pm = v.concept_at(m).parent;
                sibling = sibling || (!pm.empty() && pm == v.concept_at(l).parent);
            }
        const auto sp = stemmed.rfind(' ');
        const bool last_word = sp != std::string::npos && stemmed.substr(sp + 1) == head_key;
        if ((sibling || last_word) &&
            std::none_of(out.begin(), out.end(), [&](const LabelScore& s) { return s.label == label; }))
            out.push_back({label, kMinLabelScore});
    }
    return out;
}
} // namespace

std::vector<LabelScore> score_labels(const std::string& phrase,
                                     const std::vector<std::string>& scene_labels) {
    const Vocabulary& vocab = Vocabulary::builtin();
    const auto tokens = tokenize(phrase);
    const auto mentions = find_mentions(tokens, scene_labels);
    const Mention* head = head_mention(mentions);
    std::string head_key;
    std::vector<int> head_concepts;
    if (head) {
        head_key = head->key;
        head_concepts = head->concepts;
        if (head_concepts.empty()) head_concepts = vocab.find_with_suffix(stem_phrase(head->text), nullptr);
    } else if (!tokens.empty()) {
        head_key = tokens.back().stem; // an unknown word: only exact or typo matches can apply
    }
    std::vector<LabelScore> out;
    if (head_key.empty()) return out;
    for (const auto& label : scene_labels) {
        if (std::any_of(out.begin(), out.end(), [&](const LabelScore& s) { return s.label == label; }))
            continue;
        const std::string stemmed = stem_phrase(label);
        const std::string key = compact_key(stemmed);
        float s = 0.0f;
        if (key == head_key) {
            s = 1.0f;
        } else {
            bool exact = false;
            const auto label_concepts = vocab.find_with_suffix(stemmed, &exact);
            s = concept_score(head_concepts, label_concepts, exact);
            // A label the vocabulary does not know, whose last word is the phrase ("lamp base" is not a
            // lamp, but "wooden crate" is a crate): treat it as a kind of the phrase.
            if (s == 0.0f && label_concepts.empty()) {
                const auto sp = stemmed.rfind(' ');
                if (sp != std::string::npos && stemmed.substr(sp + 1) == head_key) s = 0.75f;
            }
            if (s == 0.0f && head_concepts.empty() && one_typo_apart(key, head_key)) s = 0.6f;
        }
        if (s >= kMinLabelScore) out.push_back({label, s});
    }
    if (out.empty()) out = fallback_labels(head_key, head_concepts, scene_labels);
    std::stable_sort(out.begin(), out.end(),
                     [](const LabelScore& a, const LabelScore& b) { return a.score > b.score; });
    return out;
}

std::vector<std::string> match_labels(const std::string& phrase,
                                      const std::vector<std::string>& scene_labels) {
    std::vector<std::string> out;
    for (const auto& s : score_labels(phrase, scene_labels))
        out.push_back(s.label);
    return out;
}

} // namespace sg
