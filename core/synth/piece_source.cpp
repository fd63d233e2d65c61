#include "synth/piece_source.h"

#include "synth/classify.h"
#include "util/error.h"

#include <iostream>

namespace sg::synth {

namespace {
const std::vector<std::pair<std::string, glm::vec3>>& palette() {
    static const std::vector<std::pair<std::string, glm::vec3>> p = {
        {"red", {0.75f, 0.12f, 0.1f}},    {"blue", {0.14f, 0.3f, 0.72f}},   {"green", {0.2f, 0.55f, 0.24f}},
        {"yellow", {0.92f, 0.8f, 0.2f}},  {"black", {0.07f, 0.07f, 0.07f}}, {"white", {0.94f, 0.94f, 0.92f}},
        {"orange", {0.92f, 0.46f, 0.1f}}, {"purple", {0.45f, 0.2f, 0.62f}}};
    return p;
}
} // namespace

const std::vector<std::string>& tint_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, c] : palette())
            n.push_back(name);
        return n;
    }();
    return names;
}

PieceSource::PieceSource(const std::vector<Library>& libs) {
    for (const auto& lib : libs)
        for (const auto& e : lib.entries)
            if (auto label = furniture_label(e))
                candidates_[*label].push_back({&lib, &e});
            else if (auto kind = opening_kind(e))
                candidates_[opening_key(*kind)].push_back({&lib, &e});
}

std::optional<Piece> PieceSource::pick(const std::string& label, Rng& rng, const Filter& filter,
                                       std::optional<glm::vec3> resize_cm, const std::string& as_label) {
    auto it = candidates_.find(label);
    if (it == candidates_.end()) return std::nullopt;
    std::vector<Candidate> options;
    for (const auto& c : it->second)
        if (!filter || filter(*c.entry)) options.push_back(c);
    rng.shuffle(options);
    for (const auto& c : options) {
        const glm::vec3 size = resize_cm.value_or(c.entry->size_cm);
        const std::string key = c.lib->key + "|" + c.entry->model + "|" + std::to_string(size.x) + "x" +
                                std::to_string(size.y) + "x" + std::to_string(size.z);
        if (failed_.count(c.lib->key + "|" + c.entry->model)) continue;
        auto& slot = cache_[key];
        if (!slot) {
            try {
                slot = std::make_shared<const Model>(load_model(*c.lib, *c.entry, size));
            } catch (const Error& err) {
                cache_.erase(key);
                failed_.insert(c.lib->key + "|" + c.entry->model);
                const std::string w =
                    "model '" + c.entry->name + "' (" + c.entry->id + ") skipped: " + err.what();
                warnings_.insert(w);
                std::cerr << "warning: " << w << "\n";
                continue;
            }
        }
        Piece p;
        p.label = as_label.empty() ? label : as_label;
        p.model_name = c.entry->name;
        if (resize_cm) {
            char buf[96];
            std::snprintf(buf, sizeof buf, " (resized to %.0fx%.0fx%.0f cm)", double(size.x), double(size.y),
                          double(size.z));
            p.model_name += buf;
        }
        p.catalog_id = c.entry->id;
        p.library = c.lib->key;
        p.creator = c.entry->creator;
        p.license = model_license(*c.lib, *c.entry);
        p.model = slot;
        p.elevation = c.entry->elevation_cm / 100.0f;
        return p;
    }
    return std::nullopt;
}

Piece tinted(const Piece& p, const std::string& name) {
    glm::vec3 color(0.5f);
    for (const auto& [n, c] : palette())
        if (n == name) color = c;
    // The material covering the most area is what people name the colour after.
    const Model& m = *p.model;
    std::vector<double> area(m.materials.size(), 0.0);
    for (const auto& t : m.triangles) {
        const auto& a = m.positions[t.v[0]];
        area[size_t(t.material)] +=
            double(glm::length(glm::cross(m.positions[t.v[1]] - a, m.positions[t.v[2]] - a)));
    }
    size_t best = 0;
    for (size_t i = 1; i < area.size(); ++i)
        if (area[i] > area[best]) best = i;
    Piece out = p;
    out.tint.assign(m.materials.size(), std::nullopt);
    if (!area.empty()) out.tint[best] = color;
    out.tint_name = name;
    return out;
}

} // namespace sg::synth
