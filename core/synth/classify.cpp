#include "synth/classify.h"

#include <algorithm>
#include <cctype>

namespace sg::synth {

namespace {
std::string lower(std::string s) {
    for (auto& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

struct Rule {
    const char* phrase; // matched as a substring of the lower-case name
    const char* label;  // nullptr: not a class we use
};

// Order matters: the first phrase found in the name decides ("towel rack" before "towel").
const Rule kRules[] = {
    {"bedside", "nightstand"},
    {"nightstand", "nightstand"},
    {"baby bed", nullptr},
    {"bunk", "bed"},
    {"bed", "bed"},
    {"desk lamp", "lamp"},
    {"floor lamp", "lamp"},
    {"japanese lantern", "lamp"},
    {"lamp", "lamp"},
    {"desk", "desk"},
    {"armchair", "armchair"},
    {"sofa", "sofa"},
    {"couch", "sofa"},
    {"stool", "stool"},
    {"piano bench", "bench"},
    {"relax chair", nullptr},
    {"deck chair", nullptr},
    {"folding chair", nullptr},
    {"chair", "chair"},
    {"television cabinet", "tv stand"},
    {"tv", "tv"},
    {"television", "tv"},
    {"coffee table", "coffee table"},
    {"pool table", nullptr},
    {"football table", nullptr},
    {"technical table", "table"},
    {"table", "table"},
    {"bookcase", "bookshelf"},
    {"vertical shelves", "bookshelf"},
    {"shelves", "shelf"},
    {"wardrobe", "wardrobe"},
    {"cupboard", "cabinet"},
    {"drawers cabinet", "cabinet"},
    {"sink cabinet", "sink"},
    {"corner cabinet", nullptr},
    {"cabinet", "kitchen cabinet"},
    {"large fridge", "refrigerator"},
    {"refrigerator", "refrigerator"},
    {"fridge", "refrigerator"},
    {"oven", "oven"},
    {"cooktop", "stove"},
    {"stove", "stove"},
    {"range hood", "range hood"},
    {"toilet paper", "toilet paper dispenser"},
    {"toilet brush", nullptr},
    {"toilet", "toilet"},
    {"washbasin", "sink"},
    {"vanity", "bathroom vanity"},
    {"shower stall", "shower"},
    {"towel rack", "towel rack"},
    {"towel", "towel"},
    {"flower box", nullptr},
    {"plant", "plant"},
    {"orchid", "plant"},
    {"cactus", "plant"},
    {"dustbin", "trash can"},
    {"trash", "trash can"},
    {"radiator", "radiator"},
    {"white board", "whiteboard"},
    {"whiteboard", "whiteboard"},
    {"speaker", "speaker"},
    {"grand piano", "piano"},
    {"table fan", "fan"},
    {"ceiling fan", nullptr},
    {"rigged fan", "fan"},
    {"teddy", "teddy bear"},
    {"coffee brewer", "coffee maker"},
    {"coffee cup", "cup"},
    {"plastic cup", "cup"},
    {"beer glass", "cup"},
    {"milk", "bottle"},
    {"yogurt bottle", "bottle"},
    {"flacon", "bottle"},
    {"handbag", "bag"},
    {"briefcase", "bag"},
    {"electric guitar", "guitar"},
    {"basketball", "ball"},
    {"cuckoo clock", "clock"},
    {"extinguisher", "fire extinguisher"},
};
} // namespace

std::optional<std::string> furniture_label(const CatalogEntry& e) {
    static const char* outdoor[] = {"Exterior", "Vehicles", "Characters", "Staircases"};
    if (std::any_of(std::begin(outdoor), std::end(outdoor), [&](const char* c) { return e.category == c; }))
        return std::nullopt;
    if (e.door_or_window) return std::nullopt; // doors and windows are placed by the room shell
    const std::string name = lower(e.name);
    for (const auto& r : kRules)
        if (name.find(r.phrase) != std::string::npos) {
            if (!r.label) return std::nullopt;
            // A lamp hung high is a ceiling or wall light: no nightstand can carry it.
            if (std::string(r.label) == "lamp" && e.elevation_cm > 50.0f) return std::nullopt;
            return std::string(r.label);
        }
    return std::nullopt;
}

std::optional<std::string> opening_kind(const CatalogEntry& e) {
    if (!e.door_or_window) return std::nullopt;
    const std::string name = lower(e.name);
    for (const char* skip : {"garage", "gate", "service hatch", "round", "half", "arched", "triangle"})
        if (name.find(skip) != std::string::npos) return std::nullopt; // shapes a rectangle hole does not fit
    if (name.find("window") != std::string::npos) return std::string("window");
    if (name.find("door") != std::string::npos) return std::string("door");
    return std::nullopt;
}

} // namespace sg::synth
