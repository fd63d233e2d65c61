#include "agent/scoring_params.h"

#include "agent/relation_scorers.h"
#include "util/error.h"

namespace sg {

ScoringParams::ScoringParams() {
    for (const auto& scorer : relation_detail::relation_scorers())
        weights[scorer.kind] = scorer.weight;
}

float ScoringParams::weight(RelationKind kind) const {
    auto it = weights.find(kind);
    return it == weights.end() ? default_weight : it->second;
}

nlohmann::json ScoringParams::to_json() const {
    nlohmann::json j = nlohmann::json::object();
#define SG_SCORING_FIELD(name, value) j[#name] = name;
    SG_SCORING_FIELDS(SG_SCORING_FIELD)
#undef SG_SCORING_FIELD
    nlohmann::json w = nlohmann::json::object();
    for (const auto& [k, v] : weights)
        w[to_string(k)] = v;
    j["weights"] = w;
    return j;
}

ScoringParams ScoringParams::from_json(const nlohmann::json& o) {
    ScoringParams p;
    if (!o.is_object()) throw Error("agent options", "expected a JSON object");
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (it.key() == "weights") {
            if (!it->is_object()) throw Error("agent options.weights", "expected an object");
            for (auto w = it->begin(); w != it->end(); ++w) {
                const auto kind = relation_kind_from_string(w.key());
                if (!kind || !w->is_number())
                    throw Error("agent options.weights." + w.key(), "unknown kind or not a number");
                p.weights[*kind] = w->get<float>();
            }
            continue;
        }
        float* field = nullptr;
#define SG_SCORING_FIELD(name, value)                                                                        \
    if (it.key() == #name) field = &p.name;
        SG_SCORING_FIELDS(SG_SCORING_FIELD)
#undef SG_SCORING_FIELD
        if (!field) throw Error("agent options." + it.key(), "unknown field");
        if (!it->is_number()) throw Error("agent options." + it.key(), "expected a number");
        *field = it->get<float>();
    }
    return p;
}

} // namespace sg
