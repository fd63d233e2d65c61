// The relations behind the generated queries. Each check compares the target with every other
// object of its class (its distractors) and keeps the query only when the answer is clear.
#include "synth/queries.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace sg::synth {

namespace {
glm::vec2 xy(const Box& b) {
    return glm::vec2(b.center);
}
float hdist(const QueryObject& a, const QueryObject& b) {
    return glm::length(xy(a.box) - xy(b.box));
}
glm::vec2 front_of(int yaw) {
    static const glm::vec2 dirs[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
    return dirs[((yaw % 4) + 4) % 4];
}
float overlap_1d(float a0, float a1, float b0, float b1) {
    return std::max(0.0f, std::min(a1, b1) - std::max(a0, b0));
}
// Fraction of a's footprint that lies over (or under) b's.
float footprint_overlap(const Box& a, const Box& b) {
    const float ox = overlap_1d(a.min().x, a.max().x, b.min().x, b.max().x);
    const float oy = overlap_1d(a.min().y, a.max().y, b.min().y, b.max().y);
    const float area = a.size.x * a.size.y;
    return area > 0 ? ox * oy / area : 0.0f;
}

struct Index {
    const std::vector<QueryObject>& objs;
    std::map<std::string, std::vector<const QueryObject*>> by_label;
    explicit Index(const std::vector<QueryObject>& o) : objs(o) {
        for (const auto& x : objs)
            by_label[x.label].push_back(&x);
    }
    [[nodiscard]] const std::vector<const QueryObject*>& same(const std::string& l) const {
        return by_label.at(l);
    }
    [[nodiscard]] bool unique(const std::string& l) const {
        return by_label.count(l) && by_label.at(l).size() == 1;
    }
    [[nodiscard]] const QueryObject* find(int id) const {
        for (const auto& x : objs)
            if (x.id == id) return &x;
        return nullptr;
    }
};

void add(std::vector<QueryCandidate>& out, const char* type, int target, std::string text) {
    out.push_back({type, target, std::move(text)});
}

// Winner of a scored set (lower is better) when it beats the runner-up by the margins: score at most
// ratio times the runner-up's (ratio 0: no ratio test, for scores that may be negative) and by gap.
template <class Score>
const QueryObject* clear_min(const std::vector<const QueryObject*>& set, Score score, float ratio,
                             float gap) {
    if (set.size() < 2) return nullptr;
    std::vector<std::pair<float, const QueryObject*>> s;
    for (auto* o : set)
        s.push_back({score(*o), o});
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && a.second->id < b.second->id);
    });
    if ((ratio > 0 && s[0].first > ratio * s[1].first) || s[1].first - s[0].first < gap) return nullptr;
    return s[0].second;
}
} // namespace

// Things people stand in front of and face when they say "facing the ...".
bool facing_anchor(const std::string& l) {
    static const std::set<std::string> big = {
        "bed",          "sofa",      "desk",    "tv",    "wardrobe", "door",  "window",          "whiteboard",
        "refrigerator", "bookshelf", "cabinet", "piano", "toilet",   "shelf", "bathroom vanity", "oven",
        "sink"};
    return big.count(l) > 0;
}

bool landmark(const QueryObject& o, const std::vector<QueryObject>& all) {
    const auto same =
        std::count_if(all.begin(), all.end(), [&](const QueryObject& x) { return x.label == o.label; });
    return same == 1 && std::max({o.box.size.x, o.box.size.y, o.box.size.z}) >= 0.4f;
}

std::vector<QueryCandidate> all_query_candidates(const std::vector<QueryObject>& objects,
                                                 const QueryMargins& m) {
    std::vector<QueryCandidate> out;
    const Index ix(objects);
    // Anchors: unique-class objects ("the door" names exactly one) big enough to be landmarks; "the
    // chair closest to the cup" is not how people locate a chair.
    std::vector<const QueryObject*> anchors;
    for (const auto& o : objects)
        if (ix.unique(o.label) && std::max({o.box.size.x, o.box.size.y, o.box.size.z}) >= 0.4f)
            anchors.push_back(&o);

    for (const auto& [label, same] : ix.by_label) {
        if (same.size() == 1) {
            add(out, "unique", same[0]->id, "the " + label);
            continue;
        }
        // Colour: the only one of its class with that colour, and the colour covers a good part of it.
        for (auto* t : same) {
            if (t->color_share < 0.3f) continue;
            bool alone = std::none_of(same.begin(), same.end(),
                                      [&](auto* o) { return o != t && o->color == t->color; });
            if (alone) add(out, "color", t->id, "the " + t->color + " " + label);
        }
        // Size superlatives.
        auto vol = [](const QueryObject& o) { return o.box.volume(); };
        if (auto* t = clear_min(
                same, [&](const QueryObject& o) { return 1.0f / std::max(1e-6f, vol(o)); },
                1.0f / m.size_ratio, 0.0f))
            add(out, "largest", t->id, "the largest " + label);
        if (auto* t = clear_min(same, vol, 1.0f / m.size_ratio, 0.0f))
            add(out, "smallest", t->id, "the smallest " + label);
        auto top = [](const QueryObject& o) { return o.box.size.z; };
        if (auto* t = clear_min(
                same, [&](const QueryObject& o) { return -top(o); }, 0.0f, m.height_gap))
            add(out, "tallest", t->id, "the tallest " + label);
        if (auto* t = clear_min(same, top, 1.0f / 1.15f, m.height_gap))
            add(out, "shortest", t->id, "the shortest " + label);

        for (auto* a : anchors) {
            if (a->label == label) continue;
            auto d = [&](const QueryObject& o) { return hdist(o, *a); };
            if (auto* t = clear_min(same, d, m.closer_ratio, m.min_distance_gap))
                add(out, "closest", t->id, "the " + label + " closest to the " + a->label);
            if (auto* t = clear_min(
                    same, [&](const QueryObject& o) { return 1.0f / std::max(0.05f, d(o)); }, m.closer_ratio,
                    0.0f)) {
                // The farthest must also be farther by the absolute gap.
                float second = 0;
                for (auto* o : same)
                    if (o != t) second = std::max(second, d(*o));
                if (d(*t) - second >= m.min_distance_gap)
                    add(out, "farthest", t->id, "the " + label + " farthest from the " + a->label);
            }
            // Ordinal from the anchor: 2nd and 3rd, with clear gaps on both sides.
            if (same.size() >= 3) {
                std::vector<std::pair<float, const QueryObject*>> s;
                for (auto* o : same)
                    s.push_back({d(*o), o});
                std::sort(s.begin(), s.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
                static const char* ordinals[] = {"first", "second", "third"};
                for (size_t k = 1; k < std::min<size_t>(3, s.size()); ++k) {
                    const bool before = s[k].first - s[k - 1].first >= m.min_distance_gap;
                    const bool after = k + 1 >= s.size() || s[k + 1].first - s[k].first >= m.min_distance_gap;
                    if (before && after)
                        add(out, "ordinal", s[k].second->id,
                            "the " + std::string(ordinals[k]) + " " + label + " from the " + a->label);
                }
            }
            if (!has_front(a->label) || !facing_anchor(a->label)) continue;
            // Left / right as seen by someone facing the anchor.
            const glm::vec2 f = front_of(a->yaw), right(-f.y, f.x);
            auto lat = [&](const QueryObject& o) { return glm::dot(xy(o.box) - xy(a->box), right); };
            const bool two = same.size() == 2;
            if (auto* t = clear_min(same, lat, 0.0f, m.lateral_gap))
                add(out, "left_right", t->id,
                    two ? "facing the " + a->label + ", the " + label + " on the left"
                        : "the leftmost " + label + " when facing the " + a->label);
            if (auto* t = clear_min(
                    same, [&](const QueryObject& o) { return -lat(o); }, 0.0f, m.lateral_gap))
                add(out, "left_right", t->id,
                    two ? "facing the " + a->label + ", the " + label + " on the right"
                        : "the rightmost " + label + " when facing the " + a->label);
            // In front of / behind the anchor's own front, within its width.
            auto zone = [&](const QueryObject& o, float sign, float slack) {
                const glm::vec2 dlt = xy(o.box) - xy(a->box);
                const float along = sign * glm::dot(dlt, f);
                const float depth_a = std::abs(glm::dot(glm::vec2(a->box.size), f)) * 0.5f;
                const float width_a = std::abs(glm::dot(glm::vec2(a->box.size), right)) * 0.5f;
                return along > depth_a - slack && along < depth_a + 1.5f + slack &&
                       std::abs(glm::dot(dlt, right)) < width_a + slack;
            };
            for (float sign : {1.0f, -1.0f}) {
                std::vector<const QueryObject*> in;
                bool near_miss = false;
                for (auto* o : same) {
                    if (zone(*o, sign, 0.0f))
                        in.push_back(o);
                    else if (zone(*o, sign, 0.5f))
                        near_miss = true;
                }
                if (in.size() == 1 && !near_miss)
                    add(out, sign > 0 ? "front" : "behind", in[0]->id,
                        "the " + label + (sign > 0 ? " in front of the " : " behind the ") + a->label);
            }
        }
    }
    // Support relations: on / under, and above / below by height with overlapping footprints.
    for (const auto& t : objects) {
        const auto& same = ix.same(t.label);
        if (same.size() < 2) continue;
        if (const QueryObject* s = ix.find(t.support)) {
            const bool alone = std::none_of(same.begin(), same.end(), [&](auto* o) {
                const QueryObject* os = ix.find(o->support);
                return o != &t && os && os->label == s->label;
            });
            if (alone) add(out, "on", t.id, "the " + t.label + " on the " + s->label);
        }
        for (const auto& a : objects) {
            if (a.label == t.label || !ix.unique(a.label) || footprint_overlap(t.box, a.box) < 0.3f) continue;
            const bool is_above = t.box.min().z >= a.box.max().z - 0.02f;
            const bool is_below = t.box.max().z <= a.box.min().z + 0.02f;
            if (!is_above && !is_below) continue;
            const bool alone = std::none_of(same.begin(), same.end(), [&](auto* o) {
                if (o == &t || footprint_overlap(o->box, a.box) < 0.05f) return false;
                return is_above ? o->box.min().z >= a.box.max().z - 0.1f
                                : o->box.max().z <= a.box.min().z + 0.1f;
            });
            if (!alone) continue;
            if (t.support == a.id) continue; // already "on"
            if (a.support == t.id)
                add(out, "under", t.id, "the " + t.label + " under the " + a.label);
            else
                add(out, is_above ? "above" : "below", t.id,
                    "the " + t.label + (is_above ? " above the " : " below the ") + a.label);
        }
    }
    // Between two anchors (two unique objects, or the two objects of a pair class).
    std::vector<std::pair<std::pair<const QueryObject*, const QueryObject*>, std::string>> pairs;
    for (size_t i = 0; i < anchors.size(); ++i)
        for (size_t j = i + 1; j < anchors.size(); ++j)
            pairs.push_back(
                {{anchors[i], anchors[j]}, "the " + anchors[i]->label + " and the " + anchors[j]->label});
    for (const auto& [label, same] : ix.by_label)
        if (same.size() == 2) pairs.push_back({{same[0], same[1]}, "the two " + plural(label)});
    for (const auto& [ab, phrase] : pairs) {
        const glm::vec2 A = xy(ab.first->box), B = xy(ab.second->box);
        const float len = glm::length(B - A);
        if (len < 1.0f) continue;
        // How far the segment between the anchors passes from the footprint (0 when it crosses it),
        // and where along the segment the object's centre projects.
        auto between = [&](const QueryObject& o) {
            const glm::vec2 lo = glm::vec2(o.box.min()), hi = glm::vec2(o.box.max());
            float dist = 1e9f;
            for (int k = 0; k <= 64; ++k) {
                const glm::vec2 q = A + (B - A) * (float(k) / 64.0f);
                dist = std::min(dist, glm::length(glm::max(glm::max(lo - q, q - hi), glm::vec2(0.0f))));
            }
            const float s = glm::dot(xy(o.box) - A, B - A) / (len * len);
            return std::pair<float, float>(s, dist);
        };
        for (const auto& [label, same] : ix.by_label) {
            // A unique class needs no relation to be found, but "the bed between the two nightstands" is
            // how people say it, so the pair-of-a-class form keeps unique targets.
            const bool pair_of_class = ab.first->label == ab.second->label;
            if ((same.size() < 2 && !pair_of_class) || label == ab.first->label || label == ab.second->label)
                continue;
            const QueryObject* winner = nullptr;
            float best = 1e9f, runner = 1e9f;
            for (auto* o : same) {
                const auto [s, dist] = between(*o);
                const float d = (s <= 0.1f || s >= 0.9f) ? 1e9f : dist;
                if (d < best)
                    runner = best, best = d, winner = o;
                else
                    runner = std::min(runner, d);
            }
            if (!winner || best > 0.15f || runner < best + 0.5f) continue;
            add(out, "between", winner->id, "the " + label + " between " + phrase);
        }
    }
    viewpoint_candidates(objects, m, out);
    return out;
}

} // namespace sg::synth
