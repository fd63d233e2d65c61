#include "language/query_structure.h"

#include <array>
#include <utility>

namespace sg {

namespace {
constexpr std::array<std::pair<RelationKind, const char*>, 25> kNames{{
    {RelationKind::Near, "near"},
    {RelationKind::Closest, "closest"},
    {RelationKind::Farthest, "farthest"},
    {RelationKind::Opposite, "opposite"},
    {RelationKind::Left, "left"},
    {RelationKind::Right, "right"},
    {RelationKind::Front, "front"},
    {RelationKind::Behind, "behind"},
    {RelationKind::On, "on"},
    {RelationKind::Above, "above"},
    {RelationKind::Under, "under"},
    {RelationKind::Inside, "inside"},
    {RelationKind::Between, "between"},
    {RelationKind::Facing, "facing"},
    {RelationKind::Largest, "largest"},
    {RelationKind::Smallest, "smallest"},
    {RelationKind::Tallest, "tallest"},
    {RelationKind::Shortest, "shortest"},
    {RelationKind::Longest, "longest"},
    {RelationKind::Highest, "highest"},
    {RelationKind::Lowest, "lowest"},
    {RelationKind::Corner, "corner"},
    {RelationKind::RoomCenter, "room_center"},
    {RelationKind::Middle, "middle"},
    {RelationKind::NearWall, "near_wall"},
}};

} // namespace

std::string to_string(RelationKind kind);

namespace {
nlohmann::json selectors_json(const std::vector<RelationKind>& kinds) {
    nlohmann::json j = nlohmann::json::array();
    for (auto k : kinds)
        j.push_back(to_string(k));
    return j;
}
} // namespace

std::string to_string(RelationKind kind) {
    for (const auto& [k, n] : kNames)
        if (k == kind) return n;
    return "near";
}

std::optional<RelationKind> relation_kind_from_string(const std::string& name) {
    for (const auto& [k, n] : kNames)
        if (name == n) return k;
    return std::nullopt;
}

nlohmann::json QueryStructure::to_json() const {
    nlohmann::json rel = nlohmann::json::array();
    for (const auto& r : relations)
        rel.push_back({{"kind", to_string(r.kind)},
                       {"anchors", r.anchors},
                       {"negated", r.negated},
                       {"excludes_one", r.excludes_one},
                       {"count", r.count},
                       {"within_m", r.within_m},
                       {"at_end", r.at_end},
                       {"at_corner", r.at_corner},
                       {"reversed", r.reversed},
                       {"ordinal", r.ordinal},
                       {"strength", r.strength},
                       {"text", r.text},
                       {"anchor_selectors", selectors_json(r.anchor_selectors)}});
    return {
        {"target",
         {{"phrase", target.phrase},
          {"colors", target.colors},
          {"shapes", target.shapes},
          {"negated_colors", target.negated_colors},
          {"restrictive", target.restrictive}}},
        {"relations", rel},
        {"viewpoint",
         {{"facing", viewpoint.facing}, {"standing_at", viewpoint.standing_at}, {"text", viewpoint.text}}},
        {"mentions", mentions},
        {"target_reason", target_reason}};
}

QueryStructure QueryStructure::from_json(const nlohmann::json& j) {
    QueryStructure q;
    if (!j.is_object()) return q;
    const auto strings = [](const nlohmann::json& o, const char* key) {
        std::vector<std::string> v;
        if (auto it = o.find(key); it != o.end() && it->is_array())
            for (const auto& s : *it)
                if (s.is_string()) v.push_back(s.get<std::string>());
        return v;
    };
    if (auto t = j.find("target"); t != j.end() && t->is_object()) {
        q.target.phrase = t->value("phrase", std::string());
        q.target.colors = strings(*t, "colors");
        q.target.shapes = strings(*t, "shapes");
        q.target.negated_colors = strings(*t, "negated_colors");
        q.target.restrictive = t->value("restrictive", false);
    }
    if (auto rs = j.find("relations"); rs != j.end() && rs->is_array())
        for (const auto& r : *rs) {
            if (!r.is_object()) continue;
            const auto kind = relation_kind_from_string(r.value("kind", std::string()));
            if (!kind) continue;
            Relation rel;
            rel.kind = *kind;
            rel.anchors = strings(r, "anchors");
            rel.negated = r.value("negated", false);
            rel.excludes_one = r.value("excludes_one", false);
            rel.count = r.value("count", -1);
            rel.within_m = r.value("within_m", 0.0f);
            rel.at_end = r.value("at_end", false);
            rel.at_corner = r.value("at_corner", false);
            rel.reversed = r.value("reversed", false);
            rel.ordinal = r.value("ordinal", 0);
            rel.strength = r.value("strength", 1.0f);
            rel.text = r.value("text", std::string());
            for (const auto& name : strings(r, "anchor_selectors"))
                if (const auto k = relation_kind_from_string(name)) rel.anchor_selectors.push_back(*k);
            q.relations.push_back(rel);
        }
    if (auto v = j.find("viewpoint"); v != j.end() && v->is_object()) {
        q.viewpoint.facing = v->value("facing", std::string());
        q.viewpoint.standing_at = v->value("standing_at", std::string());
        q.viewpoint.text = v->value("text", std::string());
    }
    q.mentions = strings(j, "mentions");
    q.target_reason = j.value("target_reason", std::string());
    return q;
}

} // namespace sg
