#include "synth/queries.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace sg::synth {

bool has_front(const std::string& label) {
    static const std::set<std::string> fronts = {"bed",
                                                 "sofa",
                                                 "armchair",
                                                 "chair",
                                                 "desk",
                                                 "tv",
                                                 "monitor",
                                                 "wardrobe",
                                                 "cabinet",
                                                 "bookshelf",
                                                 "shelf",
                                                 "whiteboard",
                                                 "door",
                                                 "window",
                                                 "refrigerator",
                                                 "oven",
                                                 "kitchen cabinet",
                                                 "sink",
                                                 "toilet",
                                                 "bathroom vanity",
                                                 "nightstand",
                                                 "piano",
                                                 "tv stand",
                                                 "radiator"};
    return fronts.count(label) > 0;
}

std::string plural(const std::string& label) {
    if (label.size() >= 5 && label.compare(label.size() - 5, 5, "shelf") == 0)
        return label.substr(0, label.size() - 1) + "ves";
    if (label.size() >= 2 && (label.compare(label.size() - 2, 2, "ch") == 0 || label.back() == 's'))
        return label + "es";
    return label + "s";
}

bool view_dependent(const std::string& utterance) {
    static const std::set<std::string> words = {"front",  "behind",   "back",      "right",   "left",
                                                "facing", "leftmost", "rightmost", "looking", "across"};
    std::stringstream ss(utterance);
    for (std::string w; ss >> w;) {
        while (!w.empty() && !std::isalpha(static_cast<unsigned char>(w.back())))
            w.pop_back();
        if (words.count(w)) return true;
    }
    return false;
}

std::vector<nlohmann::ordered_json>
generate_queries(const std::string& scene_id, const std::vector<QueryObject>& objects, int count, Rng& rng) {
    const auto candidates = all_query_candidates(objects);
    // Group by type, shuffle within each, then take round-robin so every relation is represented.
    std::map<std::string, std::vector<const QueryCandidate*>> by_type;
    for (const auto& c : candidates)
        by_type[c.type].push_back(&c);
    std::vector<std::string> types;
    for (auto& [t, v] : by_type) {
        rng.shuffle(v);
        types.push_back(t);
    }
    // Unique-class queries are the easy baseline; keep them from crowding out relations.
    // No relation may fill more than a quarter of the scene's queries.
    std::map<std::string, size_t> cap;
    for (const auto& t : types)
        cap[t] = std::max<size_t>(3, size_t(count) / 4);
    cap["unique"] = std::max<size_t>(2, size_t(count) / 8);
    std::vector<const QueryCandidate*> chosen;
    std::set<std::string> seen;
    std::map<std::string, size_t> taken, cursor;
    // A second pass with looser caps fills up scenes whose relations are few (a small bathroom).
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1)
            for (const auto& t : types)
                if (t != "unique") cap[t] = std::max<size_t>(cap[t], size_t(count) / 2);
        for (bool progress = true; progress && int(chosen.size()) < count;) {
            progress = false;
            for (const auto& t : types) {
                if (int(chosen.size()) >= count) break;
                auto& v = by_type[t];
                while (cursor[t] < v.size() && taken[t] < cap[t]) {
                    const QueryCandidate* c = v[cursor[t]++];
                    if (!seen.insert(c->utterance).second) continue;
                    chosen.push_back(c);
                    ++taken[t];
                    progress = true;
                    break;
                }
            }
        }
    }
    std::map<std::string, int> class_count;
    for (const auto& o : objects)
        ++class_count[o.label];
    std::vector<nlohmann::ordered_json> out;
    for (size_t i = 0; i < chosen.size(); ++i) {
        const QueryCandidate& c = *chosen[i];
        const QueryObject* t = nullptr;
        for (const auto& o : objects)
            if (o.id == c.target) t = &o;
        char id[32];
        std::snprintf(id, sizeof id, "_q%03zu", i);
        nlohmann::ordered_json j;
        j["id"] = scene_id + id;
        j["dataset"] = "synth";
        j["scene_id"] = scene_id;
        j["target_id"] = c.target;
        j["target_label"] = t->label;
        j["utterance"] = c.utterance;
        j["gt_box"] = {t->box.center.x, t->box.center.y, t->box.center.z,
                       t->box.size.x,   t->box.size.y,   t->box.size.z};
        j["unique"] = class_count[t->label] == 1;
        j["easy"] = class_count[t->label] <= 2;
        j["view_dep"] = view_dependent(c.utterance);
        j["relation"] = c.type;
        out.push_back(std::move(j));
    }
    return out;
}

} // namespace sg::synth
