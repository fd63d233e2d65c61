// Relations that compare the candidates with each other (leftmost, largest, in the middle) or with
// the room (in the corner, against the wall, in the centre of the room).
#include "agent/relation_scorers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace sg::relation_detail {

namespace {

float wall_distance(const Box& b, const Box& room) {
    const glm::vec3 lo = room.min(), hi = room.max();
    const float dx = std::max(0.0f, std::min(b.min().x - lo.x, hi.x - b.max().x));
    const float dy = std::max(0.0f, std::min(b.min().y - lo.y, hi.y - b.max().y));
    return std::min(dx, dy);
}

float corner_distance(const Box& b, const Box& room) {
    const glm::vec3 lo = room.min(), hi = room.max();
    const float dx = std::max(0.0f, std::min(b.min().x - lo.x, hi.x - b.max().x));
    const float dy = std::max(0.0f, std::min(b.min().y - lo.y, hi.y - b.max().y));
    return std::sqrt(dx * dx + dy * dy);
}

// "the back left corner": of the room's four corners, the one furthest that way for the viewer.
// "the right corner" names a side only: either corner on that side.
std::vector<glm::vec3> named_corners(const std::vector<RelationKind>& sides, const Box& room,
                                     const ViewerFrame& v) {
    const glm::vec3 lo = room.min(), hi = room.max();
    std::vector<std::pair<float, glm::vec3>> scored;
    bool lateral = false, depth = false;
    for (const glm::vec3 c : {glm::vec3{lo.x, lo.y, lo.z}, glm::vec3{hi.x, lo.y, lo.z},
                              glm::vec3{hi.x, hi.y, lo.z}, glm::vec3{lo.x, hi.y, lo.z}}) {
        float s = 0.0f;
        for (RelationKind k : sides) {
            lateral |= k == RelationKind::Left || k == RelationKind::Right;
            depth |= k == RelationKind::Behind || k == RelationKind::Front;
            if (k == RelationKind::Left) s -= v.lateral(c);
            if (k == RelationKind::Right) s += v.lateral(c);
            if (k == RelationKind::Behind) s += v.depth(c);
            if (k == RelationKind::Front) s -= v.depth(c);
        }
        scored.emplace_back(s, c);
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<glm::vec3> out{scored[0].second};
    if (lateral != depth) out.push_back(scored[1].second);
    return out;
}

float floor_distance(const glm::vec3& a, const glm::vec3& b) {
    return glm::length(glm::vec2(a.x - b.x, a.y - b.y));
}

// Ordinals count from the named side: "second from the left" is rank 2 of the bearings ascending.
std::vector<float> low_or_rank(const std::vector<float>& v, int ordinal, float tau) {
    return ordinal > 0 ? pick_rank(v, ordinal) : prefer_low(v, tau);
}

// f(box) for each candidate.
template <class F> std::vector<float> each(const RelationInput& in, F f) {
    std::vector<float> v;
    for (const Object* c : in.candidates)
        v.push_back(f(c->box));
    return v;
}

float log_volume(const Box& b) {
    return std::log(std::max(b.volume(), 1e-6f));
}

// "the second chair from the left" among many: counted along the row the target stands in, not
// across the room (ScanRefer's classrooms: over all their chairs such picks were right about as often
// as chance). Rows are bands of depth for the viewer, split where the candidates' depths leave a gap;
// the Nth from that side of every row long enough is a match, and the other relations choose the row.
std::vector<float> side_rank(const std::vector<float>& side, const RelationInput& in, int ordinal,
                             float tau) {
    const size_t n = side.size();
    if (ordinal <= 0 || in.params.row_pick_min <= 0.0f || float(n) < in.params.row_pick_min)
        return low_or_rank(side, ordinal, tau);
    std::vector<size_t> by_depth(n);
    std::iota(by_depth.begin(), by_depth.end(), 0);
    const auto depth = each(in, [&](const Box& b) { return in.viewer.depth(b.center); });
    std::stable_sort(by_depth.begin(), by_depth.end(),
                     [&](size_t a, size_t b) { return depth[a] < depth[b]; });
    std::vector<float> out(n, 0.0f);
    for (size_t begin = 0; begin < n;) {
        size_t end = begin + 1;
        while (end < n && depth[by_depth[end]] - depth[by_depth[end - 1]] < in.params.row_gap_m)
            ++end;
        if (end - begin >= size_t(ordinal)) {
            std::vector<float> row;
            for (size_t k = begin; k < end; ++k)
                row.push_back(side[by_depth[k]]);
            const auto ranked = pick_rank(row, ordinal);
            for (size_t k = begin; k < end; ++k)
                out[by_depth[k]] = ranked[k - begin];
        }
        begin = end;
    }
    return out;
}

} // namespace

std::vector<float> leftmost(const Relation& r, const RelationInput& in) {
    return side_rank(each(in, [&](const Box& b) { return in.viewer.bearing(b.center); }), in, r.ordinal,
                     in.params.bearing_tau);
}
std::vector<float> rightmost(const Relation& r, const RelationInput& in) {
    return side_rank(each(in, [&](const Box& b) { return -in.viewer.bearing(b.center); }), in, r.ordinal,
                     in.params.bearing_tau);
}
std::vector<float> frontmost(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [&](const Box& b) { return in.viewer.depth(b.center); }), r.ordinal,
                       in.params.depth_tau);
}
std::vector<float> backmost(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [&](const Box& b) { return -in.viewer.depth(b.center); }), r.ordinal,
                       in.params.depth_tau);
}
std::vector<float> largest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return -log_volume(b); }), r.ordinal, in.params.size_tau);
}
std::vector<float> smallest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return log_volume(b); }), r.ordinal, in.params.size_tau);
}
std::vector<float> tallest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return -b.size.z; }), r.ordinal, in.params.height_tau);
}
std::vector<float> shortest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return b.size.z; }), r.ordinal, in.params.height_tau);
}
std::vector<float> longest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return -std::max(b.size.x, b.size.y); }), r.ordinal,
                       2.0f * in.params.height_tau);
}
std::vector<float> highest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return -b.center.z; }), r.ordinal, in.params.level_tau);
}
std::vector<float> lowest(const Relation& r, const RelationInput& in) {
    return low_or_rank(each(in, [](const Box& b) { return b.center.z; }), r.ordinal, in.params.level_tau);
}

std::vector<float> in_corner(const Relation& r, const RelationInput& in) {
    if (!r.anchor_selectors.empty()) {
        const auto corners = named_corners(r.anchor_selectors, in.room, in.viewer);
        return prefer_low(each(in,
                               [&](const Box& b) {
                                   float d = std::numeric_limits<float>::max();
                                   for (const auto& c : corners)
                                       d = std::min(d, floor_distance(b.center, c));
                                   return d;
                               }),
                          2.0f * in.params.corner_tau);
    }
    return prefer_low(each(in, [&](const Box& b) { return corner_distance(b, in.room); }),
                      in.params.corner_tau);
}
std::vector<float> against_wall(const Relation&, const RelationInput& in) {
    return prefer_low(each(in, [&](const Box& b) { return wall_distance(b, in.room); }), in.params.wall_tau);
}
std::vector<float> in_room_centre(const Relation&, const RelationInput& in) {
    return prefer_low(each(in, [&](const Box& b) { return floor_distance(b.center, in.room.center); }),
                      in.params.room_center_tau);
}
namespace {
// How well the candidate sits between two others: on opposite sides of it (the cosine of the angle at it
// near -1), about as far from each, and close (`span` metres: the fit halves every 0.7 span of the two
// distances together). The middle of a row of three, or of its own row among many.
float between_two(const glm::vec3& p, const glm::vec3& q, const glm::vec3& r, float span) {
    const glm::vec2 a(q.x - p.x, q.y - p.y), b(r.x - p.x, r.y - p.y);
    const float la = glm::length(a), lb = glm::length(b);
    if (la < 1e-3f || lb < 1e-3f) return 0.0f;
    const float opposite = std::max(0.0f, -glm::dot(a, b) / (la * lb));
    const float balance = std::min(la, lb) / std::max(la, lb);
    return opposite * opposite * opposite * opposite * balance * std::exp(-(la + lb) / span);
}
} // namespace

std::vector<float> in_middle(const Relation&, const RelationInput& in) {
    glm::vec3 mean(0.0f);
    for (const Object* c : in.candidates)
        mean += c->box.center;
    mean /= float(in.candidates.size());
    // Among the candidates first; the room centre breaks the tie between two.
    std::vector<float> central = prefer_low(each(in,
                                                 [&](const Box& b) {
                                                     return floor_distance(b.center, mean) +
                                                            0.3f * floor_distance(b.center, in.room.center);
                                                 }),
                                            in.params.middle_tau);
    // Three or more of the named kind: the one between two others, the middle of its row, with the most
    // central of a row of four or more preferred. Every object of the scene, when the name matched
    // none, makes no row.
    const size_t n = in.candidates.size();
    if (n < 3 || !in.named_kind || in.params.middle_span <= 0.0f) return central;
    std::vector<float> local(n, 0.0f);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k)
                if (j != i && k != i)
                    local[i] = std::max(
                        local[i], between_two(in.candidates[i]->box.center, in.candidates[j]->box.center,
                                              in.candidates[k]->box.center, in.params.middle_span));
    if (*std::max_element(local.begin(), local.end()) <= 0.0f) return central;
    local = normalise_max(local);
    const float share = std::clamp(in.params.middle_central_share, 0.0f, 1.0f);
    for (size_t i = 0; i < n; ++i)
        local[i] = (1.0f - share) * local[i] + share * central[i];
    return normalise_max(local);
}

std::vector<float> score_unary(const Relation& r, const RelationInput& in) {
    const Ranking rank = relation_scorer(r.kind).without_anchor;
    return rank ? rank(r, in) : std::vector<float>{}; // nullptr: the kind needs an anchor
}

} // namespace sg::relation_detail
