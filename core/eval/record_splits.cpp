#include "eval/record_splits.h"

#include <optional>

namespace sg {

std::vector<std::string> record_splits(const nlohmann::json& r) {
    std::vector<std::string> s;
    const std::string dataset = r.value("dataset", std::string());
    auto flag = [&](const char* key) -> std::optional<bool> {
        auto it = r.find(key);
        if (it == r.end() || !it->is_boolean()) return std::nullopt;
        return it->get<bool>();
    };
    if (dataset == "nr3d") {
        if (auto e = flag("easy")) s.push_back(*e ? "nr3d easy" : "nr3d hard");
        if (auto v = flag("view_dep")) s.push_back(*v ? "nr3d view-dep" : "nr3d view-indep");
    } else if (dataset == "scanrefer") {
        if (auto u = flag("unique")) s.push_back(*u ? "scanrefer unique" : "scanrefer multiple");
    }
    return s;
}

} // namespace sg
