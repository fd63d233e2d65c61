#include "eval/result_rows.h"

#include "eval/failure_stage.h"
#include "eval/results_log.h"
#include "util/error.h"
#include "util/json_file.h"

#include <algorithm>
#include <fstream>
#include <map>

namespace sg {

namespace {
std::optional<bool> flag(const nlohmann::json& j, const char* name) {
    if (!j.contains(name) || !j[name].is_boolean()) return std::nullopt;
    return j[name].get<bool>();
}
std::string text(const nlohmann::json& j, const char* name) {
    return j.contains(name) && j[name].is_string() ? j[name].get<std::string>() : std::string();
}
} // namespace

std::vector<std::string> ResultRow::splits() const {
    std::vector<std::string> out;
    if (!dataset.empty()) out.push_back(dataset);
    if (easy) out.push_back(*easy ? "easy" : "hard");
    if (view_dep) out.push_back(*view_dep ? "view-dep" : "view-indep");
    if (unique) out.push_back(*unique ? "unique" : "multiple");
    if (!split.empty()) out.push_back(split);
    return out;
}

ResultRow parse_result_row(const nlohmann::json& j, int line) {
    if (!j.is_object()) throw Error("line " + std::to_string(line), "expected a JSON object");
    auto need = [&](const char* name) -> const nlohmann::json& {
        if (!j.contains(name))
            throw Error("line " + std::to_string(line), std::string("missing '") + name + "'");
        return j[name];
    };
    ResultRow r;
    r.line = line;
    try {
        r.id = need("id").is_string() ? need("id").get<std::string>() : need("id").dump();
        r.scene_id = need("scene_id").get<std::string>();
        r.utterance = need("utterance").get<std::string>();
        r.target_id = need("target_id").get<int>();
        const auto& p = need("predicted_id");
        if (!p.is_null()) r.predicted_id = p.get<int>();
    } catch (const nlohmann::json::exception& e) {
        throw Error("line " + std::to_string(line), std::string("bad field: ") + e.what());
    }
    if (j.contains("correct") && j["correct"].is_boolean())
        r.correct = j["correct"].get<bool>();
    else if (j.contains("id_match") && j["id_match"].is_boolean())
        r.correct = j["id_match"].get<bool>();
    else
        r.correct = r.predicted_id && *r.predicted_id == r.target_id;
    r.dataset = text(j, "dataset");
    r.target_label = text(j, "target_label");
    r.split = text(j, "split");
    r.easy = flag(j, "easy");
    r.view_dep = flag(j, "view_dep");
    r.unique = flag(j, "unique");
    if (j.contains("parse") && j["parse"].is_object()) r.parse = j["parse"];
    if (const auto c = j.find("ceiling"); c != j.end() && c->is_object()) {
        r.target_marked = flag(*c, "target_marked");
        if (const auto m = c->find("markers"); m != c->end() && m->is_number_integer())
            r.markers = m->get<int>();
        if (const auto px = c->find("target_visible_pixels"); px != c->end() && px->is_number_integer())
            r.target_visible_pixels = px->get<int>();
    }
    if (!r.correct) r.failure = to_string(failure_of(j)); // older runs lack the field: the same rule
    return r;
}

RecordedRoots recorded_scene_roots(const std::filesystem::path& results_file) {
    namespace fs = std::filesystem;
    RecordedRoots out;
    const fs::path dir = results_file.parent_path();
    const fs::path config = (dir.empty() ? fs::path(".") : dir) / "config.json";
    std::ifstream in(config);
    if (!in) return out;
    nlohmann::json j;
    try {
        j = read_json_file(config);
    } catch (const Error& e) {
        out.error = e.what();
        return out;
    }
    std::error_code ec;
    auto add = [&](const fs::path& p) {
        if (p.empty() || !fs::is_directory(p, ec)) return;
        if (std::find(out.roots.begin(), out.roots.end(), p) == out.roots.end()) out.roots.push_back(p);
    };
    for (const char* key : {"scenes", "olt"}) {
        const std::string recorded = text(j, key);
        if (recorded.empty()) continue;
        const fs::path p(recorded);
        // A relative path is relative to the folder; an absolute one may have moved with it, so its
        // last component beside the results is tried before the path itself.
        add(p.is_relative() ? dir / p : dir / p.filename());
        add(p);
    }
    return out;
}

size_t fill_from_queries(std::vector<ResultRow>& rows, const std::vector<LabeledQuery>& queries) {
    std::map<std::string, const LabeledQuery*> by_id;
    for (const auto& q : queries)
        by_id[q.text.id] = &q;
    size_t filled = 0;
    for (auto& r : rows) {
        const auto it = by_id.find(r.id);
        if (it == by_id.end()) continue;
        const GroundTruth& t = it->second->truth;
        const bool before = r.easy || r.view_dep || r.unique;
        if (!r.easy) r.easy = t.easy;
        if (!r.view_dep) r.view_dep = t.view_dep;
        if (!r.unique) r.unique = t.unique;
        if (r.dataset.empty()) r.dataset = t.dataset;
        if (r.target_label.empty()) r.target_label = t.target_label;
        filled += !before && (r.easy || r.view_dep || r.unique);
    }
    return filled;
}

std::vector<ResultRow> read_results_jsonl(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path.string(), "cannot open the results file");
    const ResultsFile file = read_results_file(path); // final records only, as the run's summary counts
    std::vector<ResultRow> rows;
    rows.reserve(file.records.size());
    for (size_t i = 0; i < file.records.size(); ++i)
        try {
            rows.push_back(parse_result_row(file.records[i], int(file.lines[i])));
        } catch (const Error& e) {
            throw e.within(path.string());
        }
    return rows;
}

} // namespace sg
