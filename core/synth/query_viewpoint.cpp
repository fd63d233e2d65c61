// Front / behind from a stated viewpoint: a viewer faces landmark V (looking along -front(V));
// "behind R" is farther from the viewer than landmark R, "in front of R" nearer, within R's width.
#include "synth/queries.h"

#include <cmath>
#include <map>

namespace sg::synth {

namespace {
glm::vec2 front_of(int yaw) {
    static const glm::vec2 dirs[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
    return dirs[((yaw % 4) + 4) % 4];
}
} // namespace

void viewpoint_candidates(const std::vector<QueryObject>& objects, const QueryMargins& m,
                          std::vector<QueryCandidate>& out) {
    std::map<std::string, std::vector<const QueryObject*>> by_label;
    for (const auto& o : objects)
        by_label[o.label].push_back(&o);
    for (const auto& v : objects) {
        if (!landmark(v, objects) || !has_front(v.label) || !facing_anchor(v.label)) continue;
        const glm::vec2 f = front_of(v.yaw), look = -f, right(-f.y, f.x);
        for (const auto& r : objects) {
            if (&r == &v || !landmark(r, objects)) continue;
            const glm::vec2 rc(r.box.center);
            const float half_depth = std::abs(glm::dot(glm::vec2(r.box.size), look)) * 0.5f;
            const float half_width = std::abs(glm::dot(glm::vec2(r.box.size), right)) * 0.5f;
            for (const auto& [label, same] : by_label) {
                if (same.size() < 2 || label == v.label || label == r.label) continue;
                for (float sign : {1.0f, -1.0f}) { // +1: behind R (farther from the viewer)
                    auto zone = [&](const QueryObject& o, float slack) {
                        const glm::vec2 d = glm::vec2(o.box.center) - rc;
                        const float along = sign * glm::dot(d, look);
                        return along > half_depth - slack && along < half_depth + 1.5f + slack &&
                               std::abs(glm::dot(d, right)) < half_width + slack;
                    };
                    const QueryObject* hit = nullptr;
                    int inside = 0;
                    bool near_miss = false;
                    for (auto* o : same) {
                        if (zone(*o, 0.0f))
                            ++inside, hit = o;
                        else if (zone(*o, m.min_distance_gap + 0.2f))
                            near_miss = true;
                    }
                    if (inside != 1 || near_miss) continue;
                    out.push_back({sign > 0 ? "view_behind" : "view_front", hit->id,
                                   "facing the " + v.label + ", the " + label +
                                       (sign > 0 ? " behind the " : " in front of the ") + r.label});
                }
            }
        }
    }
}

} // namespace sg::synth
