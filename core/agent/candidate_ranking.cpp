#include "agent/candidate_ranking.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sg {

namespace {
// With a floor, a relation's score counts on a log scale, so a candidate that clearly fails one
// relation is pushed back harder than a linear sum would (log-linear evidence, floored for safety).
float evidence_value(float s, float log_floor) {
    if (log_floor <= 0.0f || log_floor >= 1.0f) return s;
    return 1.0f + std::log(std::max(s, log_floor)) / -std::log(log_floor);
}
} // namespace

Ranking rank_candidates(const std::vector<const Object*>& candidates, const std::vector<float>& label_scores,
                        std::vector<RelationEvidence> evidence, const std::vector<float>& attribute_scores,
                        float label_weight, float log_floor) {
    Ranking r;
    r.evidence = std::move(evidence);
    for (size_t i = 0; i < candidates.size(); ++i) {
        CandidateScore c;
        c.id = candidates[i]->id;
        c.label = candidates[i]->label;
        c.detector_score = candidates[i]->score;
        c.label_score = i < label_scores.size() ? label_scores[i] : 0.0f;
        c.total = label_weight * c.label_score + (i < attribute_scores.size() ? attribute_scores[i] : 0.0f);
        for (const auto& e : r.evidence)
            if (i < e.scores.size()) c.total += e.weight * evidence_value(e.scores[i], log_floor);
        r.candidates.push_back(c);
        // Ties keep the earlier candidate, so the answer never depends on floating-point noise order.
        if (r.best < 0 || c.total > r.candidates[size_t(r.best)].total + 1e-6f) r.best = int(i);
    }
    return r;
}

nlohmann::json to_json(const Ranking& r) {
    nlohmann::json rel = nlohmann::json::array();
    for (const auto& e : r.evidence) {
        nlohmann::json scores = nlohmann::json::object();
        for (size_t i = 0; i < e.scores.size() && i < r.candidates.size(); ++i)
            scores[std::to_string(r.candidates[i].id)] = e.scores[i];
        rel.push_back({{"kind", to_string(e.relation.kind)},
                       {"anchors", e.relation.anchors},
                       {"anchor_ids", e.anchor_ids},
                       {"negated", e.relation.negated},
                       {"reversed", e.relation.reversed},
                       {"ordinal", e.relation.ordinal},
                       {"weight", e.weight},
                       {"scores", scores},
                       {"note", e.note}});
    }
    nlohmann::json cands = nlohmann::json::array();
    for (const auto& c : r.candidates) {
        nlohmann::json j = {
            {"id", c.id}, {"label", c.label}, {"label_score", c.label_score}, {"total", c.total}};
        if (c.detector_score) j["detector_score"] = *c.detector_score;
        cands.push_back(std::move(j));
    }
    return {{"relations", rel},
            {"candidates", cands},
            {"chosen", r.best >= 0 ? nlohmann::json(r.candidates[size_t(r.best)].id) : nlohmann::json()}};
}

std::string explain_best(const Ranking& r) {
    if (r.best < 0) return "no candidate";
    const auto& c = r.candidates[size_t(r.best)];
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s %d (label %.2f", c.label.c_str(), c.id, c.label_score);
    std::string s = buf;
    for (const auto& e : r.evidence)
        if (size_t(r.best) < e.scores.size()) {
            std::snprintf(buf, sizeof buf, ", %s%s %.2f", e.relation.negated ? "not " : "",
                          to_string(e.relation.kind).c_str(), e.scores[size_t(r.best)]);
            s += buf;
        }
    std::snprintf(buf, sizeof buf, ") total %.2f of %zu candidates", c.total, r.candidates.size());
    return s + buf;
}

std::string describe(const Ranking& r) {
    std::string s;
    char buf[256];
    for (const auto& e : r.evidence) {
        std::string anchors;
        for (const auto& a : e.relation.anchors)
            anchors += (anchors.empty() ? "" : ", ") + a;
        std::snprintf(buf, sizeof buf, "%s%s%s(%s) x%.2f%s%s\n", e.relation.negated ? "not " : "",
                      e.relation.reversed ? "reversed " : "", to_string(e.relation.kind).c_str(),
                      anchors.c_str(), e.weight, e.note.empty() ? "" : ": ", e.note.c_str());
        s += buf;
    }
    for (size_t i = 0; i < r.candidates.size(); ++i) {
        const auto& c = r.candidates[i];
        std::snprintf(buf, sizeof buf, "%s id %d %s: label %.2f", int(i) == r.best ? "*" : " ", c.id,
                      c.label.c_str(), c.label_score);
        s += buf;
        if (c.detector_score) {
            std::snprintf(buf, sizeof buf, ", detector %.2f", *c.detector_score);
            s += buf;
        }
        for (const auto& e : r.evidence)
            if (i < e.scores.size()) {
                std::snprintf(buf, sizeof buf, ", %s %.2f", to_string(e.relation.kind).c_str(), e.scores[i]);
                s += buf;
            }
        std::snprintf(buf, sizeof buf, " -> %.2f\n", c.total);
        s += buf;
    }
    if (r.best >= 0) s += "Predicted ID: " + std::to_string(r.candidates[size_t(r.best)].id) + "\n";
    return s;
}

} // namespace sg
