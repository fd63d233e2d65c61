#include "eval/record_check.h"

#include "util/error.h"
#include "util/json_file.h"

#include <initializer_list>

namespace sg {

namespace {
using json = nlohmann::json;

enum Kind : unsigned { kString = 1, kNumber = 2, kBool = 4, kNull = 8, kObject = 16, kArray = 32 };

bool is(const json& v, unsigned kinds) {
    return ((kinds & kString) && v.is_string()) || ((kinds & kNumber) && v.is_number()) ||
           ((kinds & kBool) && v.is_boolean()) || ((kinds & kNull) && v.is_null()) ||
           ((kinds & kObject) && v.is_object()) || ((kinds & kArray) && v.is_array());
}

std::string kind_text(unsigned kinds) {
    std::string s;
    for (const auto& [k, name] :
         std::initializer_list<std::pair<unsigned, const char*>>{{kString, "a string"},
                                                                 {kNumber, "a number"},
                                                                 {kBool, "true or false"},
                                                                 {kObject, "an object"},
                                                                 {kArray, "a list"},
                                                                 {kNull, "null"}})
        if (kinds & k) s += (s.empty() ? "" : " or ") + std::string(name);
    return s;
}

struct Field {
    const char* name;
    unsigned kinds;
};

void check_fields(const json& obj, std::initializer_list<Field> fields, const std::string& ctx) {
    for (const auto& f : fields)
        if (auto it = obj.find(f.name); it != obj.end() && !is(*it, f.kinds))
            throw Error(ctx + "." + f.name, "expected " + kind_text(f.kinds) + ", got " + json_excerpt(*it));
}
} // namespace

void check_result_record(const json& r, const std::string& ctx) {
    if (!r.is_object()) throw Error(ctx, "expected a result record (an object), got " + json_excerpt(r));
    if (!r.contains("id")) throw Error(ctx + ".id", "missing");
    // What the report, the metrics, the prompt ceiling and --resume read, with the types they read.
    check_fields(r,
                 {{"id", kString},
                  {"scene_id", kString},
                  {"dataset", kString},
                  {"utterance", kString},
                  {"target_label", kString},
                  {"error", kString},
                  {"view", kString},
                  {"render_mode", kString},
                  {"target_id", kNumber},
                  {"predicted_id", kNumber | kNull},
                  {"predicted_box", kArray | kNull},
                  {"iou", kNumber},
                  {"ms", kNumber},
                  {"correct", kBool},
                  {"id_match", kBool},
                  {"failed", kBool},
                  {"easy", kBool | kNull},
                  {"view_dep", kBool | kNull},
                  {"unique", kBool | kNull},
                  {"usage", kObject},
                  {"times_ms", kObject},
                  {"ceiling", kObject}},
                 ctx);
    if (const auto it = r.find("predicted_box"); it != r.end() && it->is_array())
        for (const auto& x : *it)
            if (!x.is_number())
                throw Error(ctx + ".predicted_box", "expected numbers, got " + json_excerpt(x));
    if (const auto it = r.find("usage"); it != r.end()) {
        check_fields(*it,
                     {{"requests", kNumber},
                      {"attempts", kNumber},
                      {"cache_hits", kNumber},
                      {"latency_ms", kNumber},
                      {"prompt_tokens", kNumber},
                      {"completion_tokens", kNumber},
                      {"total_tokens", kNumber},
                      {"by_endpoint", kObject}},
                     ctx + ".usage");
        if (const auto ep = it->find("by_endpoint"); ep != it->end())
            for (const auto& [url, e] : ep->items()) {
                const std::string where = ctx + ".usage.by_endpoint[" + json_excerpt(json(url)) + "]";
                if (!e.is_object()) throw Error(where, "expected an object, got " + json_excerpt(e));
                check_fields(e, {{"attempts", kNumber}, {"errors", kNumber}, {"latency_ms", kNumber}}, where);
            }
    }
    if (const auto it = r.find("ceiling"); it != r.end()) {
        check_fields(*it,
                     {{"target_marked", kBool | kNull},
                      {"anchor_marked", kBool | kNull},
                      {"all_candidates_marked", kBool},
                      {"markers", kNumber},
                      {"overlapping_markers", kNumber}},
                     ctx + ".ceiling");
    }
}

} // namespace sg
