#include "agent/fragment_prior.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace sg {

std::vector<float> fragment_prior(const Scene& scene, const std::vector<const Object*>& candidates,
                                  float weight, float ratio) {
    std::vector<float> out(candidates.size(), 0.0f);
    if (weight <= 0.0f || ratio <= 0.0f) return out;
    std::map<std::string, std::vector<float>> volumes;
    for (const auto& o : scene.objects)
        volumes[o.label].push_back(std::max(o.box.volume(), 1e-6f));
    std::map<std::string, float> median;
    for (auto& [label, v] : volumes) {
        if (v.size() < 2) continue; // alone in its class: nothing to compare with
        std::sort(v.begin(), v.end());
        const size_t n = v.size();
        median[label] = n % 2 ? v[n / 2] : 0.5f * (v[n / 2 - 1] + v[n / 2]);
    }
    for (size_t i = 0; i < candidates.size(); ++i) {
        const auto it = median.find(candidates[i]->label);
        if (it == median.end()) continue;
        const float r = std::max(candidates[i]->box.volume(), 1e-6f) / it->second;
        const float shortfall = std::log(ratio / r);
        if (shortfall > 0.0f) out[i] = -weight * std::min(shortfall, std::log(20.0f));
    }
    return out;
}

} // namespace sg
