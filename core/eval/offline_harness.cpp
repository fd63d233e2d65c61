#include "eval/offline_harness.h"

#include "language/label_match.h"
#include "prompt/spatial_text.h"
#include "view/strategy.h"

#include <algorithm>

namespace sg {

namespace {
std::vector<std::string> labels_of(const Scene& scene) {
    std::vector<std::string> out;
    for (const auto& o : scene.objects)
        if (std::find(out.begin(), out.end(), o.label) == out.end()) out.push_back(o.label);
    return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}
} // namespace

HarnessTrace ground_boxes_only(const Scene& scene, const QueryText& query, Agent& agent) {
    HarnessTrace t;
    const auto labels = labels_of(scene);
    t.parse = agent.parse(query, labels, t.exchanges);
    t.target_labels = match_labels(t.parse.target, labels);
    for (const auto& o : scene.objects)
        if (contains(t.target_labels, o.label)) t.candidate_ids.push_back(o.id);
    if (t.candidate_ids.empty())
        for (const auto& o : scene.objects)
            t.candidate_ids.push_back(o.id);

    for (const auto& a : t.parse.anchors)
        for (const auto& l : match_labels(a, labels))
            if (!contains(t.anchor_labels, l)) t.anchor_labels.push_back(l);
    for (const auto& o : scene.objects) {
        if (!contains(t.anchor_labels, o.label)) continue;
        const bool anchor_is_target_phrase =
            std::any_of(t.parse.anchors.begin(), t.parse.anchors.end(), [&](const std::string& a) {
                return a == t.parse.target && contains(match_labels(a, labels), o.label);
            });
        if (anchor_is_target_phrase && contains(t.target_labels, o.label)) continue;
        t.anchor_ids.push_back(o.id);
    }
    glm::vec3 sum(0.0f);
    const auto& pool = t.anchor_ids.empty() ? t.candidate_ids : t.anchor_ids;
    for (int id : pool)
        if (const Object* o = scene.find(id)) sum += o->box.center;
    t.pseudo_anchor = t.anchor_ids.empty();
    t.anchor_point = pool.empty() ? scene.bounds().center : sum / float(pool.size());
    const Box bounds = scene.bounds();
    t.camera = query_aligned_camera(bounds, bounds.center, t.anchor_point, ViewOptions{});

    std::vector<int> all_ids;
    for (const auto& o : scene.objects)
        all_ids.push_back(o.id);
    const ChoiceContext ctx{query,        scene,    t.parse, t.candidate_ids,
                            t.anchor_ids, t.camera, nullptr, spatial_text(scene, SpatialTextOptions{}),
                            all_ids};
    t.choice = agent.choose(ctx, t.exchanges);
    if (t.choice.id)
        if (const Object* o = scene.find(*t.choice.id)) {
            t.predicted_id = o->id;
            t.predicted_box = o->box;
        }
    return t;
}

} // namespace sg
