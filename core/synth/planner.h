#pragma once
// The vocabulary the room plans are written in: catalog filters and a Planner bundling the layout,
// the piece source and the rng with the moves the plans repeat (along a wall, in a corner, on top,
// chairs around a table, colour variants).
#include "synth/piece_source.h"

#include <algorithm>

namespace sg::synth {

using Filter = PieceSource::Filter;

// Items put on a piece rest on its box top; a piece whose catalog says items rest lower (a seat, a
// shelf inside a hutch) cannot carry them without interpenetration.
inline bool flat_top(const CatalogEntry& e) {
    return !e.drop_on_top_cm || *e.drop_on_top_cm >= 0.95f * e.size_cm.z;
}
inline Filter max_size(float w, float d, float h) {
    return [=](const CatalogEntry& e) { return e.size_cm.x <= w && e.size_cm.y <= d && e.size_cm.z <= h; };
}
inline Filter both(Filter a, Filter b) {
    return [=](const CatalogEntry& e) { return a(e) && b(e); };
}

// A per-plan helper bundling the layout, the source and the rng, with the moves the plans repeat.
struct Planner {
    Layout& L;
    PieceSource& src;
    Rng& rng;

    std::optional<Piece> pick(const std::string& label, const Filter& f = {}) {
        return src.pick(label, rng, f);
    }
    // Furniture placed so far (the door and windows are not furniture).
    [[nodiscard]] int count() const {
        int n = 0;
        for (const auto& it : L.items())
            n += it.piece.label != "door" && it.piece.label != "window";
        return n;
    }
    [[nodiscard]] int count(const std::string& label) const {
        int n = 0;
        for (const auto& it : L.items())
            n += it.piece.label == label;
        return n;
    }
    // The same model again, recoloured in a colour not used yet for it, so instances differ.
    Piece variant(const Piece& p, std::vector<std::string>& used) {
        std::vector<std::string> options;
        for (const auto& n : tint_names())
            if (std::find(used.begin(), used.end(), n) == used.end()) options.push_back(n);
        if (options.empty()) return p;
        const std::string n = rng.pick(options);
        used.push_back(n);
        return tinted(p, n);
    }
    std::optional<int> wall(const std::string& label, const Filter& f = {}, std::vector<int> walls = {}) {
        if (auto p = pick(label, f)) return L.along_walls(*p, rng, walls);
        return std::nullopt;
    }
    std::optional<int> corner(const std::string& label, const Filter& f = {}) {
        if (auto p = pick(label, f)) {
            if (auto id = L.in_corner(*p, rng)) return id;
            return L.along_walls(*p, rng);
        }
        return std::nullopt;
    }
    std::optional<int> on(int support, const std::string& label, const Filter& f = {}) {
        if (auto p = pick(label, f)) return L.on_top(support, *p, rng);
        return std::nullopt;
    }
    void radiator_under_window() {
        for (const auto& o : L.room().openings)
            if (o.label == "window")
                if (auto p = pick("radiator", max_size((o.t1 - o.t0) * 100 + 20, 45, o.z0 * 100 - 5))) {
                    if (L.below_opening(o, *p)) return;
                }
    }
    // Chairs around a table: one model, some of them recoloured.
    void chairs_around(int table, const std::string& label, int max_chairs, const Filter& f = {}) {
        auto base = pick(label, f);
        if (!base) return;
        std::vector<std::string> used;
        const Piece second = variant(*base, used);
        const bool two_models = rng.chance(0.4);
        auto other = two_models ? pick(label, f) : std::nullopt;
        int n = 0;
        auto next = [&]() -> Piece {
            ++n;
            if (other && n % 2 == 0) return *other;
            return n == 2 || (n > 2 && rng.chance(0.3)) ? variant(*base, used) : (n == 3 ? second : *base);
        };
        L.around_table(table, next, max_chairs, float(rng.uniform(0.06, 0.14)), rng);
    }
    void fill_to(int target) {
        static const std::vector<std::string> fillers = {"plant",     "trash can", "cabinet", "shelf",
                                                         "bookshelf", "armchair",  "speaker", "fan"};
        for (int tries = 0; count() < target && tries < 40; ++tries) {
            const std::string& label = rng.pick(fillers);
            if (count(label) >= 2) continue;
            if (rng.chance(0.5))
                wall(label, max_size(110, 50, 200));
            else
                corner(label, max_size(110, 60, 200));
        }
    }
};

} // namespace sg::synth
