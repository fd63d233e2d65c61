#include "eval/query.h"

#include "scene/scene_limits.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/json_file.h"

#include <fstream>

namespace sg {

namespace {
std::optional<bool> optional_bool(const nlohmann::json& j, const char* key) {
    auto it = j.find(key);
    if (it == j.end() || it->is_null()) return std::nullopt;
    if (it->is_boolean()) return it->get<bool>();
    if (it->is_number_integer()) return it->get<int>() != 0;
    return std::nullopt;
}

} // namespace

LabeledQuery query_from_json(const nlohmann::json& j, const std::string& ctx) {
    try {
        LabeledQuery q;
        q.text.id = require_string(j, "id", ctx);
        q.text.scene_id = require_string(j, "scene_id", ctx);
        q.text.utterance = require_string(j, "utterance", ctx);
        q.truth.dataset = j.value("dataset", std::string());
        q.truth.target_id = checked_object_id(require_int(j, "target_id", ctx), ctx + ".target_id");
        q.truth.target_label = j.value("target_label", std::string());
        if (auto it = j.find("gt_box"); it != j.end()) {
            // A negative or infinite size would score every answer IoU 0 without a word.
            q.truth.gt_box = checked_box_json(*it, ctx + ".gt_box");
            q.truth.has_gt_box = true;
        }
        q.truth.unique = optional_bool(j, "unique");
        q.truth.easy = optional_bool(j, "easy");
        q.truth.view_dep = optional_bool(j, "view_dep");
        return q;
    } catch (const nlohmann::json::exception& e) { // a field of the wrong type
        throw Error(ctx, e.what());
    }
}

std::vector<LabeledQuery> read_queries_jsonl(const std::filesystem::path& path) {
    require_regular_file(path);
    std::ifstream f(path);
    if (!f) throw Error(path.string(), std::filesystem::exists(path) ? "cannot open" : "no such file");
    require_size_at_most(path, kMaxJsonLinesFileBytes, "a JSON Lines file");
    std::vector<LabeledQuery> out;
    std::string line;
    for (size_t n = 1; std::getline(f, line); ++n) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::string ctx = path.string() + ":" + std::to_string(n);
        out.push_back(query_from_json(parse_json_text(line, ctx), ctx));
    }
    return out;
}

} // namespace sg
