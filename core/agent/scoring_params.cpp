#include "agent/scoring_params.h"

#include "util/error.h"

#include <utility>
#include <vector>

namespace sg {

namespace {
using K = RelationKind;

std::vector<std::pair<const char*, float ScoringParams::*>> scalar_fields() {
    return {{"label_weight", &ScoringParams::label_weight},
            {"default_weight", &ScoringParams::default_weight},
            {"near_tau", &ScoringParams::near_tau},
            {"centre_share", &ScoringParams::centre_share},
            {"far_tau", &ScoringParams::far_tau},
            {"side_tau", &ScoringParams::side_tau},
            {"side_near_tau", &ScoringParams::side_near_tau},
            {"bearing_tau", &ScoringParams::bearing_tau},
            {"depth_tau", &ScoringParams::depth_tau},
            {"size_tau", &ScoringParams::size_tau},
            {"height_tau", &ScoringParams::height_tau},
            {"level_tau", &ScoringParams::level_tau},
            {"corner_tau", &ScoringParams::corner_tau},
            {"wall_tau", &ScoringParams::wall_tau},
            {"room_centre_tau", &ScoringParams::room_centre_tau},
            {"middle_tau", &ScoringParams::middle_tau},
            {"anchor_margin", &ScoringParams::anchor_margin},
            {"log_floor", &ScoringParams::log_floor},
            {"negation_weight", &ScoringParams::negation_weight},
            {"pick_pool_margin", &ScoringParams::pick_pool_margin},
            {"pool_label_share", &ScoringParams::pool_label_share},
            {"lone_label_gap", &ScoringParams::lone_label_gap},
            {"lone_label_floor", &ScoringParams::lone_label_floor},
            {"fragment_weight", &ScoringParams::fragment_weight},
            {"fragment_ratio", &ScoringParams::fragment_ratio},
            {"duplicate_iou", &ScoringParams::duplicate_iou},
            {"duplicate_contained", &ScoringParams::duplicate_contained},
            {"detection_weight", &ScoringParams::detection_weight},
            {"anchor_doubt_m", &ScoringParams::anchor_doubt_m},
            {"anchor_doubt_share", &ScoringParams::anchor_doubt_share},
            {"pick_min_score", &ScoringParams::pick_min_score}};
}
} // namespace

ScoringParams::ScoringParams()
    : weights{{K::Near, 1.33f},   {K::Closest, 1.6f},  {K::Farthest, 1.2f},    {K::Opposite, 0.6f},
              {K::Left, 0.75f},   {K::Right, 0.75f},   {K::Front, 0.8f},       {K::Behind, 0.4f},
              {K::On, 0.75f},     {K::Above, 1.06f},   {K::Under, 1.06f},      {K::Inside, 0.6f},
              {K::Between, 1.0f}, {K::Facing, 0.5f},   {K::Largest, 0.7f},     {K::Smallest, 0.7f},
              {K::Tallest, 0.7f}, {K::Shortest, 0.7f}, {K::Longest, 0.7f},     {K::Highest, 0.6f},
              {K::Lowest, 1.2f},  {K::Corner, 0.93f},  {K::RoomCenter, 0.45f}, {K::Middle, 0.7f},
              {K::NearWall, 0.5f}} {}

float ScoringParams::weight(RelationKind kind) const {
    auto it = weights.find(kind);
    return it == weights.end() ? default_weight : it->second;
}

nlohmann::json ScoringParams::to_json() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, field] : scalar_fields())
        j[name] = this->*field;
    nlohmann::json w = nlohmann::json::object();
    for (const auto& [k, v] : weights)
        w[to_string(k)] = v;
    j["weights"] = w;
    return j;
}

ScoringParams ScoringParams::from_json(const nlohmann::json& o) {
    ScoringParams p;
    if (!o.is_object()) throw Error("agent options", "expected a JSON object");
    const auto fields = scalar_fields();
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
        bool known = false;
        for (const auto& [name, field] : fields)
            if (it.key() == name) {
                if (!it->is_number()) throw Error("agent options." + it.key(), "expected a number");
                p.*field = it->get<float>();
                known = true;
            }
        if (!known) throw Error("agent options." + it.key(), "unknown field");
    }
    return p;
}

} // namespace sg
