#include "agent/relation_scores.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sg {

namespace relation_detail {

std::vector<float> prefer_low(const std::vector<float>& v, float tau) {
    if (v.empty()) return {};
    const float best = *std::min_element(v.begin(), v.end());
    std::vector<float> out;
    for (float x : v)
        out.push_back(std::exp(-(x - best) / tau));
    return out;
}

std::vector<float> prefer_high(const std::vector<float>& v, float tau) {
    if (v.empty()) return {};
    const float best = *std::max_element(v.begin(), v.end());
    std::vector<float> out;
    for (float x : v)
        out.push_back(std::exp(-(best - x) / tau));
    return out;
}

std::vector<float> pick_rank(const std::vector<float>& v, int rank) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    const int want = std::clamp(rank, 1, int(v.size())) - 1;
    std::vector<float> out(v.size(), 0.0f);
    for (size_t r = 0; r < order.size(); ++r)
        out[order[r]] = std::pow(0.3f, float(std::abs(int(r) - want)));
    return out;
}

std::vector<float> normalise_max(std::vector<float> v) {
    const float m = v.empty() ? 0.0f : *std::max_element(v.begin(), v.end());
    if (m > 1e-6f)
        for (auto& x : v)
            x /= m;
    return v;
}

float footprint_overlap(const Box& a, const Box& of) {
    const glm::vec3 lo = glm::max(a.min(), of.min()), hi = glm::min(a.max(), of.max());
    const float w = std::max(0.0f, hi.x - lo.x), l = std::max(0.0f, hi.y - lo.y);
    const float area = std::max(of.size.x * of.size.y, 1e-4f);
    return std::min(1.0f, w * l / area);
}

float footprint_gap(const Box& a, const Box& b) {
    const float dx = std::max({a.min().x - b.max().x, b.min().x - a.max().x, 0.0f});
    const float dy = std::max({a.min().y - b.max().y, b.min().y - a.max().y, 0.0f});
    return std::sqrt(dx * dx + dy * dy);
}

} // namespace relation_detail

std::vector<float> score_relation(const Relation& r, const RelationInput& in) {
    if (in.candidates.empty()) return {};
    return r.anchors.empty() ? relation_detail::score_unary(r, in) : relation_detail::score_binary(r, in);
}

} // namespace sg
