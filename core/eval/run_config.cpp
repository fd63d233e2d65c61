#include "eval/run_config.h"

#include "agent/vlm_settings.h"

namespace sg {

namespace {
bool deployment(const std::string& path) {
    const std::string vlm = "vlm.";
    return path.rfind(vlm, 0) == 0 && vlm_deployment_field(path.substr(vlm.size()));
}

void differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix,
                 std::vector<std::string>& out) {
    auto visit = [&](const std::string& key) {
        const std::string path = prefix.empty() ? key : prefix + "." + key;
        if (deployment(path)) return;
        const auto ia = a.find(key), ib = b.find(key);
        if (ia == a.end() || ib == b.end())
            out.push_back(path);
        else if (ia->is_object() && ib->is_object())
            differences(*ia, *ib, path, out);
        else if (*ia != *ib)
            out.push_back(path);
    };
    for (const auto& [k, v] : a.items())
        visit(k);
    for (const auto& [k, v] : b.items())
        if (!a.contains(k)) visit(k);
}
} // namespace

std::vector<std::string> config_differences(const nlohmann::json& stored, const nlohmann::json& wanted) {
    std::vector<std::string> out;
    if (stored.is_object() && wanted.is_object())
        differences(stored, wanted, "", out);
    else if (stored != wanted)
        out.push_back("(the whole configuration)");
    return out;
}

std::string join_fields(const std::vector<std::string>& fields) {
    constexpr size_t kShown = 6;
    std::string out;
    for (size_t i = 0; i < fields.size() && i < kShown; ++i)
        out += (out.empty() ? "" : ", ") + fields[i];
    if (fields.size() > kShown) out += " and " + std::to_string(fields.size() - kShown) + " more";
    return out;
}

} // namespace sg
