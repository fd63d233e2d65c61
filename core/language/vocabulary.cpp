#include "language/vocabulary.h"

#include "language/stemmer.h"

#include <algorithm>

namespace sg {

std::string compact_key(const std::string& stemmed_phrase) {
    std::string k;
    for (char c : stemmed_phrase)
        if (c != ' ') k += c;
    return k;
}

const Vocabulary& Vocabulary::builtin() {
    static const Vocabulary v(builtin_concepts());
    return v;
}

Vocabulary::Vocabulary(std::vector<Concept> concepts) : concepts_(std::move(concepts)) {
    for (size_t i = 0; i < concepts_.size(); ++i) {
        Concept& c = concepts_[i];
        by_name_[c.name] = int(i);
        if (std::find(c.forms.begin(), c.forms.end(), c.name) == c.forms.end()) c.forms.push_back(c.name);
        for (const auto& f : c.forms) {
            const std::string s = stem_phrase(f);
            longest_ = std::max(longest_, size_t(std::count(s.begin(), s.end(), ' ') + 1));
            for (auto* index : {&by_key_, &by_spaced_}) {
                auto& slot = (*index)[index == &by_key_ ? compact_key(s) : s];
                if (std::find(slot.begin(), slot.end(), int(i)) == slot.end()) slot.push_back(int(i));
            }
        }
    }
}

std::vector<int> Vocabulary::find(const std::string& stemmed_phrase) const {
    auto it = by_key_.find(compact_key(stemmed_phrase));
    return it == by_key_.end() ? std::vector<int>{} : it->second;
}

std::vector<int> Vocabulary::find_spaced(const std::string& stemmed_phrase) const {
    auto it = by_spaced_.find(stemmed_phrase);
    return it == by_spaced_.end() ? std::vector<int>{} : it->second;
}

int Vocabulary::index_of(const std::string& name) const {
    auto it = by_name_.find(name);
    return it == by_name_.end() ? -1 : it->second;
}

int Vocabulary::ancestor_distance(int ancestor, int descendant) const {
    int cur = descendant;
    for (int steps = 0; cur >= 0 && steps < 16; ++steps) {
        if (cur == ancestor) return steps;
        cur = index_of(concepts_[size_t(cur)].parent);
    }
    return -1;
}

bool Vocabulary::related(int a, int b) const {
    const auto& ca = concepts_[size_t(a)];
    const auto& cb = concepts_[size_t(b)];
    return std::find(ca.related.begin(), ca.related.end(), cb.name) != ca.related.end() ||
           std::find(cb.related.begin(), cb.related.end(), ca.name) != cb.related.end();
}

std::vector<int> Vocabulary::find_with_suffix(const std::string& stemmed_phrase, bool* exact) const {
    if (exact) *exact = true;
    auto hit = find(stemmed_phrase);
    if (!hit.empty()) return hit;
    if (exact) *exact = false;
    // Drop leading words one at a time: the head of an English noun phrase is at its end.
    for (size_t sp = stemmed_phrase.find(' '); sp != std::string::npos;
         sp = stemmed_phrase.find(' ', sp + 1)) {
        hit = find(stemmed_phrase.substr(sp + 1));
        if (!hit.empty()) return hit;
    }
    return {};
}

} // namespace sg
