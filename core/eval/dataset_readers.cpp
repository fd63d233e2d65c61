#include "eval/dataset_readers.h"

#include "scene/scene_limits.h"
#include "util/checked_number.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/json_file.h"
#include "util/utf8.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

namespace sg {

namespace {
std::ifstream open_or_throw(const std::filesystem::path& path) {
    require_regular_file(path);
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), "cannot open");
    return f;
}

// Keeps the first query of each id; later ones become problems.
void drop_duplicates(QueryFile& file, const std::vector<std::string>& where) {
    std::map<std::string, size_t> first;
    std::vector<LabeledQuery> kept;
    for (size_t i = 0; i < file.queries.size(); ++i) {
        const auto& id = file.queries[i].text.id;
        auto [it, fresh] = first.emplace(id, i);
        if (fresh) {
            kept.push_back(std::move(file.queries[i]));
        } else {
            file.problems.push_back(where[i] + ": duplicate id '" + id + "' (first at " + where[it->second] +
                                    "); skipped");
        }
    }
    file.queries = std::move(kept);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// Ids fit int or are refused with the field's name: get<int>() truncated 2^32 + 3 to 3.
int to_id(const nlohmann::json& v, const std::string& ctx) {
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX))
        throw Error(ctx, "expected an object id, got " + json_excerpt(v));
    if (v.is_number_integer()) return checked_object_id(v.get<int64_t>(), ctx);
    if (v.is_string()) return checked_object_id(parse_integer(v.get_ref<const std::string&>(), ctx), ctx);
    throw Error(ctx, "expected an integer, got " + json_excerpt(v));
}

int to_int(const std::string& s, const std::string& ctx) {
    return int(check_range(parse_integer(s, ctx), {double(INT32_MIN), double(INT32_MAX), "(32 bits)"}, ctx));
}
} // namespace

QueryFile read_queries_jsonl_lenient(const std::filesystem::path& path) {
    auto f = open_or_throw(path);
    require_size_at_most(path, kMaxJsonLinesFileBytes, "a JSON Lines file");
    QueryFile out;
    out.format = "jsonl";
    std::vector<std::string> where;
    std::string line;
    for (size_t n = 1; std::getline(f, line); ++n) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::string ctx = path.string() + ":" + std::to_string(n);
        try {
            out.queries.push_back(query_from_json(parse_json_text(line, ctx), ctx));
            out.has_boxes = out.has_boxes && out.queries.back().truth.has_gt_box;
            where.push_back(ctx);
        } catch (const Error& e) {
            out.problems.push_back(std::string(e.what()) + "; skipped");
        }
    }
    drop_duplicates(out, where);
    return out;
}

QueryFile read_scanrefer_json(const std::filesystem::path& path) {
    const nlohmann::json all = read_json_file(path);
    if (!all.is_array()) throw Error(path.string(), "expected a JSON array of ScanRefer entries");
    QueryFile out;
    out.format = "scanrefer-json";
    out.has_boxes = false;
    std::vector<std::string> where;
    for (size_t i = 0; i < all.size(); ++i) {
        const std::string ctx = path.string() + "[" + std::to_string(i) + "]";
        try {
            const auto& e = all[i];
            if (!e.is_object()) throw Error(ctx, "expected an object");
            auto field = [&](const char* key) -> const nlohmann::json& {
                auto it = e.find(key);
                if (it == e.end()) throw Error(ctx + "." + key, "missing");
                return *it;
            };
            LabeledQuery q;
            q.text.scene_id = field("scene_id").is_string() ? field("scene_id").get<std::string>() : "";
            if (q.text.scene_id.empty()) throw Error(ctx + ".scene_id", "expected a scene id string");
            q.truth.target_id = to_id(field("object_id"), ctx + ".object_id");
            const auto& desc = field("description");
            if (!desc.is_string() || desc.get_ref<const std::string&>().empty())
                throw Error(ctx + ".description", "expected a non-empty string");
            q.text.utterance = desc.get<std::string>();
            const int ann = e.contains("ann_id") ? to_id(e["ann_id"], ctx + ".ann_id") : int(i);
            q.truth.dataset = "scanrefer";
            if (auto it = e.find("object_name"); it != e.end() && it->is_string()) {
                q.truth.target_label = it->get<std::string>();
                std::replace(q.truth.target_label.begin(), q.truth.target_label.end(), '_', ' ');
            }
            q.text.id = "scanrefer_" + q.text.scene_id + "_" + std::to_string(q.truth.target_id) + "_" +
                        std::to_string(ann);
            out.queries.push_back(std::move(q));
            where.push_back(ctx);
        } catch (const Error& err) {
            out.problems.push_back(std::string(err.what()) + "; skipped");
        } catch (const nlohmann::json::exception& err) {
            out.problems.push_back(ctx + ": " + err.what() + "; skipped");
        }
    }
    drop_duplicates(out, where);
    return out;
}

bool read_csv_record(std::istream& in, std::vector<std::string>& fields, size_t& line_number) {
    fields.clear();
    if (in.peek() == std::char_traits<char>::eof()) return false;
    std::string field;
    bool quoted = false, any = false;
    ++line_number;
    for (int c; (c = in.get()) != std::char_traits<char>::eof();) {
        any = true;
        if (quoted) {
            if (c == '"') {
                if (in.peek() == '"') {
                    field += '"';
                    in.get();
                } else {
                    quoted = false;
                }
            } else {
                if (c == '\n') ++line_number;
                field += char(c);
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.push_back(std::move(field));
            field.clear();
        } else if (c == '\n') {
            break;
        } else if (c != '\r') {
            field += char(c);
        }
    }
    if (quoted) throw Error("line " + std::to_string(line_number), "unterminated quoted field");
    if (any) fields.push_back(std::move(field));
    return any;
}

bool nr3d_easy_from_stimulus(const std::string& stimulus_id, const std::string& context) {
    // scene-label-N-target[-distractor...]; the label itself never holds '-' (spaces become '_').
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t dash; parts.size() < 4 && (dash = stimulus_id.find('-', start)) != std::string::npos;
         start = dash + 1)
        parts.push_back(stimulus_id.substr(start, dash - start));
    parts.push_back(stimulus_id.substr(start));
    if (parts.size() < 4)
        throw Error(context, "stimulus_id '" + stimulus_id + "' is not scene-label-N-target-...");
    return to_int(parts[2], context) <= 2;
}

bool nr3d_view_dependent(const std::string& utterance) {
    static const std::set<std::string> words = {"front",  "behind",   "back",      "right",   "left",
                                                "facing", "leftmost", "rightmost", "looking", "across"};
    std::string word;
    for (char c : lower(utterance) + " ") {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            word += c;
        } else {
            if (words.count(word)) return true;
            word.clear();
        }
    }
    return false;
}

QueryFile read_nr3d_csv(const std::filesystem::path& path) {
    auto f = open_or_throw(path);
    QueryFile out;
    out.format = "nr3d-csv";
    out.has_boxes = false;
    size_t line = 0;
    std::vector<std::string> header, row;
    try {
        if (!read_csv_record(f, header, line)) throw Error("empty file");
    } catch (const Error& e) {
        throw e.within(path.string());
    }
    // A spreadsheet's export starts with a byte order mark, which would make the first column
    // "\xEF\xBB\xBFstimulus_id".
    if (!header.empty()) header[0] = std::string(without_utf8_bom(header[0]));
    std::map<std::string, size_t> col;
    for (size_t i = 0; i < header.size(); ++i)
        col[lower(header[i])] = i;
    for (const char* need : {"stimulus_id", "utterance", "target_id"})
        if (!col.count(need)) throw Error(path.string() + ":1", std::string("no '") + need + "' column");
    std::vector<std::string> where;
    for (size_t rows = 1;; ++rows) {
        const size_t first_line = line + 1;
        const std::string ctx = path.string() + ":" + std::to_string(first_line);
        try {
            if (!read_csv_record(f, row, line)) break;
        } catch (const Error& e) {
            out.problems.push_back(e.within(path.string()).what());
            break; // an unterminated quote swallows the rest of the file: nothing after it is reliable
        }
        if (row.size() == 1 && row[0].empty()) continue;
        // Invalid bytes (Latin-1 exports) become U+FFFD here, once: the id in memory is then the id that
        // results.jsonl holds, so a resumed run finds it, and every JSON writer gets valid UTF-8.
        for (auto& field : row)
            field = valid_utf8(field);
        try {
            if (row.size() != header.size())
                throw Error(ctx, std::to_string(row.size()) + " fields, the header has " +
                                     std::to_string(header.size()));
            auto get = [&](const char* name) -> std::string {
                auto it = col.find(name);
                return it == col.end() ? std::string() : row[it->second];
            };
            LabeledQuery q;
            const std::string stimulus = get("stimulus_id");
            q.text.utterance = get("utterance");
            if (q.text.utterance.empty()) throw Error(ctx + ".utterance", "empty");
            q.truth.target_id =
                checked_object_id(parse_integer(get("target_id"), ctx + ".target_id"), ctx + ".target_id");
            q.text.scene_id = get("scan_id");
            if (q.text.scene_id.empty()) q.text.scene_id = stimulus.substr(0, stimulus.find('-'));
            q.truth.dataset = "nr3d";
            q.truth.target_label = get("instance_type");
            std::replace(q.truth.target_label.begin(), q.truth.target_label.end(), '_', ' ');
            q.truth.easy = nr3d_easy_from_stimulus(stimulus, ctx + ".stimulus_id");
            q.truth.view_dep = nr3d_view_dependent(q.text.utterance);
            const std::string assignment = get("assignmentid");
            q.text.id = "nr3d_" + (assignment.empty() ? "row" + std::to_string(rows) : assignment);
            out.queries.push_back(std::move(q));
            where.push_back(ctx);
        } catch (const Error& e) {
            out.problems.push_back(std::string(e.what()) + "; skipped");
        }
    }
    drop_duplicates(out, where);
    return out;
}

QueryFile load_query_file(const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    if (ext == ".jsonl") return read_queries_jsonl_lenient(path);
    if (ext == ".json") return read_scanrefer_json(path);
    if (ext == ".csv") return read_nr3d_csv(path);
    throw Error(path.string(),
                "unknown query file type '" + ext + "' (expected .jsonl, ScanRefer .json or Nr3D .csv)");
}

} // namespace sg
