#include "language/query_structure.h"

#include "util/error.h"
#include "util/json_file.h"

namespace sg {

void to_json(nlohmann::json& j, RelationKind kind) {
    j = to_string(kind);
}

void from_json(const nlohmann::json& j, RelationKind& kind) {
    const auto k = j.is_string() ? relation_kind_from_string(j.get<std::string>()) : std::nullopt;
    if (!k) throw Error("query structure", "unknown relation kind " + json_excerpt(j));
    kind = *k;
}

nlohmann::json QueryStructure::to_json() const {
    return *this;
}

QueryStructure QueryStructure::from_json(const nlohmann::json& j) {
    try {
        return j.get<QueryStructure>();
    } catch (const nlohmann::json::exception& e) {
        throw Error("query structure", e.what());
    }
}

} // namespace sg
