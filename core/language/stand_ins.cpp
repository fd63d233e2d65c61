#include "language/stand_ins.h"

#include "language/label_match.h"

#include <algorithm>
#include <map>

namespace sg {

namespace {
const std::map<std::string, std::vector<std::string>>& table() {
    static const std::map<std::string, std::vector<std::string>> t = {
        {"window", {"curtain", "blinds", "windowsill", "window frame"}},
        {"laptop", {"keyboard", "monitor"}},
        {"computer tower", {"monitor", "keyboard"}},
        {"blackboard", {"whiteboard", "board", "bulletin board"}},
        {"closet", {"wardrobe cabinet", "closet door", "closet wall"}},
        {"counter", {"kitchen cabinet", "bathroom vanity", "cabinet", "sink"}},
        {"sink", {"bathroom vanity", "faucet", "counter"}},
        {"door", {"doorframe"}},
        {"stove", {"oven", "range hood"}},
        {"blinds", {"window", "curtain"}},
        {"bucket", {"trash can", "bin", "basket"}},
        {"poster", {"picture", "bulletin board"}},
        {"curtain", {"blinds", "window"}},
    };
    return t;
}
} // namespace

std::vector<std::string> stand_ins(const std::string& phrase) {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const auto& [name, _] : table())
            k.push_back(name);
        return k;
    }();
    // Only a close match of the phrase itself: "window" and "windows", not everything under a parent.
    const auto scored = score_labels(phrase, keys);
    if (scored.empty() || scored.front().score < 0.85f) return {};
    return table().at(scored.front().label);
}

std::vector<LabelScore> labels_or_stand_in(const std::string& phrase, const std::vector<std::string>& labels,
                                           float stand_in_score) {
    constexpr float kOwnName = 0.85f; // the stand-in's own name or a synonym, not a kind of it
    auto scored = score_labels(phrase, labels);
    if (!scored.empty()) return scored;
    for (const auto& alt : stand_ins(phrase)) {
        scored = score_labels(alt, labels);
        std::erase_if(scored, [&](const LabelScore& s) { return s.score < kOwnName; });
        if (scored.empty()) continue;
        for (auto& s : scored)
            s.score = stand_in_score;
        return scored;
    }
    return {};
}

} // namespace sg
