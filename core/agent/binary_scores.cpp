// Relations between a candidate and anchor objects. Each pair gets a fit in [0, 1]; a candidate
// takes its best anchor (any of the three doors will do for "next to the door").
#include "agent/relation_scorers.h"

#include "agent/detection_confidence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg::relation_detail {

namespace {
using K = RelationKind;

float sigmoid(float x) {
    return 1.0f / (1.0f + std::exp(-x));
}

// The "next to" distance: the gap between the boxes, with a little of the centre distance so that
// among several touching objects the one that sits closest still wins.
float proximity_distance(const Box& a, const Box& b, float centre_share) {
    return gap(a, b) + centre_share * glm::length(a.center - b.center);
}

// "next to the door" with several doors: a box of the anchor's label smaller than is usual for that
// label among the anchors (a fragment, a small door beside two big ones) is the less likely
// reference. It seems farther away: `per_efold` metres for each e-fold its volume falls short of the
// label's median, at most `cap` metres, so a fragment still counts when it is all there is nearby.
// The median, not the largest, so that one oversized (merged) detection does not demote the rest.
// "next to the other picture" names the candidates' own kind: no picture is the likelier reference.
std::vector<float> smaller_anchor_distance(const RelationInput& in, float per_efold, float cap) {
    const std::vector<const Object*>& anchors = in.anchors;
    std::vector<float> out(anchors.size(), 0.0f);
    if (per_efold <= 0.0f || cap <= 0.0f) return out;
    for (const Object* a : anchors)
        if (std::find(in.candidates.begin(), in.candidates.end(), a) != in.candidates.end()) return out;
    for (size_t i = 0; i < anchors.size(); ++i) {
        std::vector<float> volumes;
        for (const Object* b : anchors)
            if (b->label == anchors[i]->label) volumes.push_back(b->box.volume());
        std::sort(volumes.begin(), volumes.end());
        const size_t n = volumes.size();
        const float median = n % 2 ? volumes[n / 2] : 0.5f * (volumes[n / 2 - 1] + volumes[n / 2]);
        const float efolds = std::log(std::max(median, 1e-4f) / std::max(anchors[i]->box.volume(), 1e-4f));
        out[i] = std::min(cap, per_efold * std::max(0.0f, efolds));
    }
    return out;
}

// A doubted detection is a weaker reference: its fits count for less ...
float trusted_fit(float fit, const Object& anchor, const ScoringParams& p) {
    return fit * (1.0f - p.anchor_doubt_share * doubt(anchor));
}
// ... and it seems farther away than it is.
float trusted_distance(float distance, const Object& anchor, const ScoringParams& p) {
    return distance + p.anchor_doubt_m * doubt(anchor);
}

float horizontal_centre_distance(const Box& a, const Box& b) {
    return glm::length(glm::vec2(a.center.x - b.center.x, a.center.y - b.center.y));
}

// "along the table": beside one of the anchor's long sides, within its length. A round or square
// anchor has no long side, so any side will do.
float long_side_fit(const Box& c, const Box& a) {
    const bool x_long = a.size.x >= a.size.y;
    const float len = std::max(x_long ? a.size.x : a.size.y, 1e-3f);
    const float width = std::max(x_long ? a.size.y : a.size.x, 1e-3f);
    if (len < 1.25f * width) return 1.0f;
    const float along = std::abs(x_long ? c.center.x - a.center.x : c.center.y - a.center.y) / (0.5f * len);
    return sigmoid((1.0f - along) / 0.1f);
}

// The view words: on that side of the anchor in the viewer's frame, and near it.
float side_fit(float offset, const Box& s, const Box& ref, const ScoringParams& p) {
    return sigmoid(offset / p.side_tau) * std::exp(-gap(s, ref) / p.side_near_tau);
}

} // namespace

// Left and right turn to face the anchor (ViewerFrame::facing_anchor); in front and behind keep the
// engine's pose, as turning measured no better for them.
float left_of_fit(const Box& s, const Box& ref, const ViewerFrame& viewer, const ScoringParams& p) {
    const ViewerFrame v = viewer.facing_anchor(ref.center);
    return side_fit(-(v.lateral(s.center) - v.lateral(ref.center)), s, ref, p);
}
float right_of_fit(const Box& s, const Box& ref, const ViewerFrame& viewer, const ScoringParams& p) {
    const ViewerFrame v = viewer.facing_anchor(ref.center);
    return side_fit(v.lateral(s.center) - v.lateral(ref.center), s, ref, p);
}
float in_front_of_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p) {
    return side_fit(-(v.depth(s.center) - v.depth(ref.center)), s, ref, p);
}
float behind_fit(const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p) {
    return side_fit(v.depth(s.center) - v.depth(ref.center), s, ref, p);
}

float on_fit(const Box& s, const Box& ref, const ViewerFrame&, const ScoringParams&) {
    const float overlap = footprint_overlap(ref, s);
    const float dz = s.min().z - ref.max().z;
    // A pillow on a bed sits below the headboard, inside the bed's box: within the upper half of the
    // anchor and over it counts as resting on it, however tall the anchor's back is.
    const bool within_upper = s.center.z > ref.center.z && s.center.z < ref.max().z && overlap > 0.5f;
    const float on_top = std::exp(-std::max(0.0f, std::abs(dz) - 0.1f) / 0.3f);
    const float resting = within_upper ? std::max(0.8f, on_top) : s.center.z > ref.center.z ? on_top : 0.05f;
    return (0.1f + 0.9f * overlap) * resting * std::exp(-footprint_gap(s, ref) / 0.3f);
}

float above_fit(const Box& s, const Box& ref, const ViewerFrame&, const ScoringParams&) {
    const float higher = sigmoid((s.min().z - ref.max().z + 0.1f) / 0.1f);
    const float overlap = footprint_overlap(ref, s);
    return higher * (0.4f + 0.6f * overlap) * std::exp(-footprint_gap(s, ref) / 0.5f);
}

float under_fit(const Box& s, const Box& ref, const ViewerFrame&, const ScoringParams&) {
    const float lower = sigmoid((ref.center.z - s.center.z) / 0.1f);
    const float overlap = footprint_overlap(ref, s);
    return lower * (0.3f + 0.7f * overlap) * std::exp(-footprint_gap(s, ref) / 0.4f);
}

float inside_fit(const Box& s, const Box& ref, const ViewerFrame&, const ScoringParams& p) {
    const glm::vec3 lo = glm::max(s.min(), ref.min()), hi = glm::min(s.max(), ref.max());
    const glm::vec3 d = glm::max(hi - lo, glm::vec3(0.0f));
    const float inside = d.x * d.y * d.z / std::max(s.volume(), 1e-6f);
    return 0.2f * std::exp(-gap(s, ref) / p.side_near_tau) + 0.8f * std::min(1.0f, inside);
}

float along_fit(const Box& s, const Box& ref, const ViewerFrame&, const ScoringParams& p) {
    return std::exp(-gap(s, ref) / p.near_tau) * long_side_fit(s, ref);
}

namespace {

// The subject's fit to the anchor, for a kind measured by one; 0 for the others.
float pair_fit(K kind, const Box& s, const Box& ref, const ViewerFrame& v, const ScoringParams& p) {
    const RelationScorer& scorer = relation_scorer(kind);
    return scorer.with_anchor == AnchorMeasure::Fit ? scorer.fit(s, ref, v, p) : 0.0f;
}

AnchorMeasure measure_of(K kind) {
    return relation_scorer(kind).with_anchor;
}

// "across from the door": on the far side of the room from the wall the door is on, facing it. The
// anchor's nearest wall says which way is across; the candidate should be past the room's middle
// that way and not far to one side.
float opposite_fit(const Box& c, const Box& a, const Box& room) {
    const glm::vec3 lo = room.min(), hi = room.max();
    const float to_wall[4] = {a.center.x - lo.x, hi.x - a.center.x, a.center.y - lo.y, hi.y - a.center.y};
    const int wall = int(std::min_element(to_wall, to_wall + 4) - to_wall);
    const int across = wall < 2 ? 0 : 1, along = 1 - across;
    const float away = wall % 2 == 0 ? 1.0f : -1.0f; // anchor on the low wall: across is towards high
    const float half = std::max(0.5f * room.size[across], 0.25f);
    const float beyond = (c.center[across] - room.center[across]) * away / half;
    const float aside = std::abs(c.center[along] - a.center[along]) / std::max(0.5f, 0.5f * room.size[along]);
    return sigmoid(beyond / 0.3f) * std::exp(-aside);
}

// "in front of the bookcase": an object against a wall has its front towards the room, whatever the
// viewer sees. Returns the anchor's inward normal when its box is within `within_m` of a wall of the
// room (the nearest such wall), else a zero vector.
glm::vec3 room_side_of(const Box& a, const Box& room, float within_m) {
    const glm::vec3 lo = room.min(), hi = room.max();
    const float to_wall[4] = {a.min().x - lo.x, hi.x - a.max().x, a.min().y - lo.y, hi.y - a.max().y};
    const glm::vec3 inward[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    const int wall = int(std::min_element(to_wall, to_wall + 4) - to_wall);
    return to_wall[wall] <= within_m ? inward[wall] : glm::vec3(0.0f);
}

// "at the end of the table": off one of the anchor's short sides and within its width. A round or
// square anchor has no ends, so any side will do.
float end_fit(const Box& c, const Box& a) {
    const bool x_long = a.size.x >= a.size.y;
    const float len = std::max(x_long ? a.size.x : a.size.y, 1e-3f);
    const float width = std::max(x_long ? a.size.y : a.size.x, 1e-3f);
    if (len < 1.25f * width) return 1.0f;
    const glm::vec3 d = c.center - a.center;
    const float along = std::abs(x_long ? d.x : d.y) / (0.5f * len);
    const float across = std::abs(x_long ? d.y : d.x) / (0.5f * width);
    return sigmoid((along - 0.8f) / 0.1f) * std::exp(-std::max(0.0f, across - 1.0f) / 0.5f);
}

// "at the corner of the table": how close the candidate's centre is to a corner of the anchor's
// footprint, in the floor plane.
float corner_fit(const Box& c, const Box& a) {
    const float dx = std::abs(std::abs(c.center.x - a.center.x) - 0.5f * a.size.x);
    const float dy = std::abs(std::abs(c.center.y - a.center.y) - 0.5f * a.size.y);
    return std::exp(-std::sqrt(dx * dx + dy * dy) / 0.5f);
}

// Distance from the candidate to the segment joining two anchors, in the floor plane.
float between_fit(const Box& c, const Box& a, const Box& b) {
    const glm::vec2 p(c.center.x, c.center.y), pa(a.center.x, a.center.y), pb(b.center.x, b.center.y);
    const glm::vec2 ab = pb - pa;
    const float len2 = glm::dot(ab, ab);
    if (len2 < 1e-4f) return 0.0f;
    const float t = glm::dot(p - pa, ab) / len2;
    const glm::vec2 foot = pa + std::clamp(t, 0.0f, 1.0f) * ab;
    const float off = glm::length(p - foot);
    const float outside = t < 0.0f ? -t : (t > 1.0f ? t - 1.0f : 0.0f);
    return std::exp(-off / 0.5f) * std::exp(-outside * std::sqrt(len2) / 0.3f);
}

std::vector<float> score_between(const Relation& r, const RelationInput& in) {
    std::vector<float> out;
    for (const Object* c : in.candidates) {
        float best = 0.0f;
        for (size_t i = 0; i < in.anchors.size(); ++i)
            for (size_t j = i + 1; j < in.anchors.size(); ++j) {
                const Object* a = in.anchors[i];
                const Object* b = in.anchors[j];
                if (a == c || b == c) continue;
                // Two named anchors ("between the bed and the desk") pair across, not within.
                if (r.anchors.size() == 2 && a->label == b->label && in.anchors.size() > 2) continue;
                const float fit = between_fit(c->box, a->box, b->box);
                best = std::max(best, trusted_fit(trusted_fit(fit, *a, in.params), *b, in.params));
            }
        out.push_back(best);
    }
    return normalise_max(out);
}
// "the table with two chairs": count the anchors that clearly relate to each candidate.
std::vector<float> score_count(const Relation& r, const RelationInput& in) {
    std::vector<float> n;
    for (const Object* c : in.candidates) {
        int k = 0;
        for (const Object* a : in.anchors) {
            if (a == c) continue;
            const bool by_gap = measure_of(r.kind) == AnchorMeasure::Gap;
            const float fit = by_gap       ? (gap(c->box, a->box) < 0.4f ? 1.0f : 0.0f)
                              : r.reversed ? pair_fit(r.kind, a->box, c->box, in.viewer, in.params)
                                           : pair_fit(r.kind, c->box, a->box, in.viewer, in.params);
            k += fit >= 0.5f ? 1 : 0;
        }
        n.push_back(float(k));
    }
    const float most = *std::max_element(n.begin(), n.end());
    std::vector<float> out;
    for (float k : n) {
        if (r.count == Relation::kMost)
            out.push_back(most > 0.0f ? k / most : 0.0f);
        else if (r.count == Relation::kFewest)
            out.push_back(most > 0.0f ? 1.0f - k / most : 1.0f);
        else
            out.push_back(std::exp(-std::abs(k - float(r.count))));
    }
    return out;
}

// Each candidate's fit with its best anchor (never itself), scaled to a best of 1; empty when no
// candidate has an anchor but itself.
template <class Fit> std::vector<float> best_anchor_fit(const RelationInput& in, Fit fit) {
    std::vector<float> out;
    bool any = false;
    for (const Object* c : in.candidates) {
        float best = 0.0f;
        for (const Object* a : in.anchors)
            if (a != c) {
                any = true;
                best = std::max(best, trusted_fit(fit(c->box, a->box), *a, in.params));
            }
        out.push_back(best);
    }
    if (!any) return {};
    return normalise_max(out);
}

} // namespace

std::vector<float> score_binary(const Relation& r, const RelationInput& in) {
    const float inf = std::numeric_limits<float>::max();
    if (measure_of(r.kind) == AnchorMeasure::Between) return score_between(r, in);
    if (r.count >= 0) return score_count(r, in);
    if (r.kind == K::Opposite && r.ordinal == 0)
        return best_anchor_fit(in, [&](const Box& c, const Box& a) { return opposite_fit(c, a, in.room); });
    if ((r.kind == K::Front || r.kind == K::Behind) && !r.reversed && r.ordinal == 0 && r.count < 0 &&
        in.params.front_wall_m > 0.0f)
        return best_anchor_fit(in, [&](const Box& c, const Box& a) {
            const glm::vec3 n = room_side_of(a, in.room, in.params.front_wall_m);
            if (n == glm::vec3(0.0f)) return pair_fit(r.kind, c, a, in.viewer, in.params);
            const float out = glm::dot(c.center - a.center, n) * (r.kind == K::Front ? 1.0f : -1.0f);
            return sigmoid(out / in.params.side_tau) * std::exp(-gap(c, a) / in.params.side_near_tau);
        });
    if (r.kind == K::Near && r.at_end)
        return best_anchor_fit(in, [&](const Box& c, const Box& a) {
            return std::exp(-gap(c, a) / in.params.near_tau) * end_fit(c, a);
        });
    if (r.kind == K::Near && r.at_corner)
        return best_anchor_fit(in, [&](const Box& c, const Box& a) {
            return std::exp(-gap(c, a) / in.params.near_tau) * corner_fit(c, a);
        });
    const AnchorMeasure measure = measure_of(r.kind);
    const bool by_distance = measure == AnchorMeasure::Gap || measure == AnchorMeasure::CentreDistance;
    // "next to", "closest to": the distance family measured by the gap.
    const bool near_family =
        measure == AnchorMeasure::Gap && relation_spec(r.kind).family == RelationFamily::Distance;
    const std::vector<float> smaller = smaller_anchor_distance(
        in, near_family ? in.params.small_anchor_m : 0.0f, in.params.small_anchor_cap_m);
    std::vector<float> values;
    bool any = false;
    for (const Object* c : in.candidates) {
        float v = by_distance ? inf : 0.0f;
        for (size_t k = 0; k < in.anchors.size(); ++k) {
            const Object* a = in.anchors[k];
            if (a == c) continue;
            any = true;
            if (measure == AnchorMeasure::CentreDistance)
                v = std::min(v, horizontal_centre_distance(c->box, a->box));
            else if (by_distance)
                v = std::min(v, trusted_distance(proximity_distance(c->box, a->box, in.params.centre_share),
                                                 *a, in.params) +
                                    smaller[k]);
            else if (r.reversed)
                v = std::max(
                    v, trusted_fit(pair_fit(r.kind, a->box, c->box, in.viewer, in.params), *a, in.params));
            else
                v = std::max(
                    v, trusted_fit(pair_fit(r.kind, c->box, a->box, in.viewer, in.params), *a, in.params));
        }
        values.push_back(v);
    }
    if (!any) return {};
    if (!by_distance) return normalise_max(values);
    // Candidates with no anchor but themselves (same-class anchor of one) fall to the back.
    float worst = 0.0f;
    for (float v : values)
        if (v < inf) worst = std::max(worst, v);
    for (auto& v : values)
        if (v == inf) v = worst + 1.0f;
    if (measure == AnchorMeasure::CentreDistance)
        return r.ordinal > 0 ? pick_rank(std::vector<float>(values.begin(), values.end()),
                                         int(values.size()) + 1 - r.ordinal)
                             : prefer_high(values, in.params.far_tau);
    if (r.within_m > 0.0f) {
        for (auto& v : values)
            v = std::exp(-std::max(0.0f, v - r.within_m) / in.params.near_tau);
        return values;
    }
    return r.ordinal > 0 ? pick_rank(values, r.ordinal) : prefer_low(values, in.params.near_tau);
}

} // namespace sg::relation_detail
