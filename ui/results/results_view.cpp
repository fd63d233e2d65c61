#include "results/results_view.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace sg::ui {

namespace {
std::string lower(std::string s) {
    for (auto& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Datasets first, then difficulty, then view dependence, then uniqueness, then anything else.
int split_rank(const std::string& s) {
    static const std::vector<std::string> order = {"nr3d", "sr3d",     "scanrefer",  "synth",  "easy",
                                                   "hard", "view-dep", "view-indep", "unique", "multiple"};
    const auto it = std::find(order.begin(), order.end(), s);
    return it == order.end() ? int(order.size()) : int(it - order.begin());
}
} // namespace

std::vector<size_t> filter_rows(const std::vector<ResultRow>& rows, const TagStore& tags,
                                const ResultFilter& f) {
    const std::string needle = lower(f.label);
    std::vector<size_t> out;
    for (size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& r = rows[i];
        if (f.wrong_only && r.correct) continue;
        if (!f.scene.empty() && r.scene_id != f.scene) continue;
        if (!f.split.empty()) {
            const auto s = r.splits();
            if (std::find(s.begin(), s.end(), f.split) == s.end()) continue;
        }
        if (!needle.empty() && lower(r.target_label).find(needle) == std::string::npos &&
            lower(r.utterance).find(needle) == std::string::npos)
            continue;
        if (!f.tag.empty()) {
            const auto t = tags.get(r.id);
            if (f.tag == "untagged" ? t.has_value() : (!t || f.tag != to_string(*t))) continue;
        }
        out.push_back(i);
    }
    return out;
}

std::vector<SplitAccuracy> accuracy_by_split(const std::vector<ResultRow>& rows) {
    SplitAccuracy all{"all"};
    std::map<std::string, SplitAccuracy> by;
    for (const auto& r : rows) {
        ++all.total;
        all.correct += r.correct;
        for (const auto& s : r.splits()) {
            auto& a = by[s];
            a.split = s;
            ++a.total;
            a.correct += r.correct;
        }
    }
    std::vector<SplitAccuracy> out = {all};
    for (auto& [_, a] : by)
        out.push_back(a);
    std::stable_sort(out.begin() + 1, out.end(), [](const SplitAccuracy& a, const SplitAccuracy& b) {
        return split_rank(a.split) < split_rank(b.split);
    });
    return out;
}

TagCounts count_tags(const std::vector<ResultRow>& rows, const TagStore& tags) {
    TagCounts c;
    for (const auto& r : rows) {
        if (const auto t = tags.get(r.id))
            ++c.by_tag[size_t(*t)];
        else if (!r.correct)
            ++c.untagged_wrong;
    }
    return c;
}

std::vector<std::string> distinct_scenes(const std::vector<ResultRow>& rows) {
    std::set<std::string> s;
    for (const auto& r : rows)
        s.insert(r.scene_id);
    return {s.begin(), s.end()};
}

std::vector<std::string> distinct_splits(const std::vector<ResultRow>& rows) {
    std::vector<std::string> out;
    for (const auto& a : accuracy_by_split(rows))
        if (a.split != "all") out.push_back(a.split);
    return out;
}

} // namespace sg::ui
