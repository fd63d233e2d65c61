#include "results/results_view.h"

#include "eval/failure_stage.h"
#include "util/error.h"

#include <algorithm>
#include <cctype>
#include <fstream>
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

CeilingShare ceiling_share(const std::vector<ResultRow>& rows) {
    CeilingShare c;
    for (const auto& r : rows)
        if (r.target_marked) {
            ++c.rendered;
            c.target_marked += *r.target_marked;
        }
    return c;
}

std::vector<size_t> filter_rows(const std::vector<ResultRow>& rows, const TagStore& tags,
                                const ResultFilter& f) {
    const std::string needle = lower(f.label);
    std::vector<size_t> out;
    for (size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& r = rows[i];
        if (f.wrong_only && r.correct) continue;
        if (f.target_not_marked && r.target_marked.value_or(true)) continue;
        if (!f.scene.empty() && r.scene_id != f.scene) continue;
        if (!f.failure.empty() && r.failure != f.failure) continue;
        if (!f.split.empty()) {
            const auto s = r.splits();
            if (std::find(s.begin(), s.end(), f.split) == s.end()) continue;
        }
        if (!needle.empty() && lower(r.target_label).find(needle) == std::string::npos &&
            lower(r.utterance).find(needle) == std::string::npos)
            continue;
        if (!f.tag.empty()) {
            const auto t = parse_error_tag(f.tag);
            if (f.tag == "untagged" ? !tags.tags(r.id).empty() : (!t || !tags.has(r.id, *t))) continue;
        }
        out.push_back(i);
    }
    return out;
}

void sort_rows(std::vector<size_t>& visible, const std::vector<ResultRow>& rows, ResultSortKey key,
               bool descending) {
    if (key == ResultSortKey::File) {
        std::sort(visible.begin(), visible.end());
        if (descending) std::reverse(visible.begin(), visible.end());
        return;
    }
    // (has a value, value): a row without one is never above a row with one.
    auto value = [&](const ResultRow& r) -> std::pair<bool, int> {
        switch (key) {
        case ResultSortKey::TargetMarked:
            return {r.target_marked.has_value(), r.target_marked.value_or(false) ? 1 : 0};
        case ResultSortKey::VisiblePixels:
            return {r.target_marked.has_value(), r.target_visible_pixels};
        case ResultSortKey::Markers:
            return {r.target_marked.has_value(), r.markers};
        case ResultSortKey::Failure: {
            const auto s = parse_failure_stage(r.failure);
            return {s.has_value(), s ? int(*s) : 0};
        }
        case ResultSortKey::File:
            break;
        }
        return {false, 0};
    };
    std::sort(visible.begin(), visible.end()); // ties in the file's order, whatever the last sort was
    std::stable_sort(visible.begin(), visible.end(), [&](size_t a, size_t b) {
        const auto va = value(rows[a]), vb = value(rows[b]);
        if (va.first != vb.first) return va.first;
        if (!va.first) return false;
        return descending ? va.second > vb.second : va.second < vb.second;
    });
}

std::vector<std::string> distinct_failures(const std::vector<ResultRow>& rows) {
    std::vector<std::string> out;
    for (FailureStage s : kFailureStages)
        if (std::any_of(rows.begin(), rows.end(),
                        [&](const ResultRow& r) { return r.failure == to_string(s); }))
            out.emplace_back(to_string(s));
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
        const auto t = tags.tags(r.id);
        for (ErrorTag tag : t)
            ++c.by_tag[size_t(tag)];
        if (t.empty() && !r.correct) ++c.untagged_wrong;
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

namespace {
// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}
} // namespace

std::filesystem::path tags_csv_path_for(const std::filesystem::path& results) {
    return results.string() + ".tags.csv";
}

size_t write_tags_csv(const std::filesystem::path& csv, const std::vector<ResultRow>& rows,
                      const TagStore& tags) {
    std::string text = "id,scene_id,utterance,target_id,predicted_id,correct,tags,note\n";
    size_t n = 0;
    for (const auto& r : rows) {
        const auto t = tags.tags(r.id);
        const std::string note = tags.note(r.id);
        if (t.empty() && note.empty()) continue;
        std::string names;
        for (ErrorTag tag : t)
            names.append(names.empty() ? "" : ";").append(to_string(tag));
        text += csv_field(r.id) + "," + csv_field(r.scene_id) + "," + csv_field(r.utterance) + "," +
                std::to_string(r.target_id) + "," + (r.predicted_id ? std::to_string(*r.predicted_id) : "") +
                "," + (r.correct ? "true" : "false") + "," + names + "," + csv_field(note) + "\n";
        ++n;
    }
    std::ofstream out(csv, std::ios::trunc);
    if (!out || !(out << text) || !out.flush()) throw Error(csv.string(), "cannot write the tags CSV");
    return n;
}

} // namespace sg::ui
