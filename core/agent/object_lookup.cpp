#include "agent/object_lookup.h"

#include "language/label_match.h"
#include "language/stand_ins.h"

#include <algorithm>

namespace sg {

std::vector<std::string> scene_labels(const Scene& scene) {
    std::vector<std::string> out;
    for (const auto& o : scene.objects)
        if (std::find(out.begin(), out.end(), o.label) == out.end()) out.push_back(o.label);
    return out;
}

bool same_class(const std::string& a, const std::string& b, const std::vector<std::string>& labels) {
    if (a.empty() || b.empty()) return false;
    const auto la = match_labels(a, labels), lb = match_labels(b, labels);
    return !la.empty() && !lb.empty() && la.front() == lb.front();
}

glm::vec3 mean_centre(const std::vector<const Object*>& objects) {
    glm::vec3 m(0.0f);
    for (const Object* o : objects)
        m += o->box.center;
    return objects.empty() ? m : m / float(objects.size());
}

std::vector<const Object*> objects_named(const Scene& scene, const std::vector<std::string>& labels,
                                         const std::string& phrase, float margin) {
    // Nothing here is called that: the first stand-in the scene has ("the window" -> its curtain).
    const auto scored = labels_or_stand_in(phrase, labels, kMinLabelScore);
    std::vector<const Object*> out;
    if (scored.empty()) return out;
    const float cut = scored.front().score - margin;
    for (const auto& o : scene.objects)
        for (const auto& s : scored)
            if (s.label == o.label && s.score >= cut) {
                out.push_back(&o);
                break;
            }
    return out;
}

} // namespace sg
