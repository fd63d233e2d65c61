#include "synth/room_plans.h"

#include "synth/planner.h"
#include "synth/shell.h"
#include "util/error.h"

#include <algorithm>

namespace sg::synth {

namespace {
void bedroom(Planner& P) {
    auto bed = P.pick("bed", max_size(210, 235, 120));
    auto ns = P.pick("nightstand", both(max_size(60, 60, 70), flat_top));
    std::vector<std::string> used;
    const std::optional<Piece> other =
        ns && P.rng.chance(0.5) ? std::optional<Piece>(P.variant(*ns, used)) : ns;
    const float gap = float(P.rng.uniform(0.02, 0.08));
    // Bed, headboard to a wall, with a nightstand on each side: retry the spot until both fit.
    std::vector<int> stands;
    for (int attempt = 0; bed && attempt < 60; ++attempt) {
        const size_t mark = P.L.items().size();
        const int wall = int(P.rng.below(4));
        const float len = P.L.room().wall_length(wall);
        const float t = len * float(0.5 + P.rng.uniform(-0.2, 0.2));
        auto bed_id = P.L.against_wall(*bed, wall, t);
        if (!bed_id) continue;
        stands.clear();
        for (int side : {-1, 1})
            if (ns)
                if (auto id = P.L.beside(*bed_id, side < 0 ? *ns : *other, side, gap)) stands.push_back(*id);
        if (stands.size() == 2 || !ns || attempt == 59) break;
        P.L.truncate(mark);
    }
    for (int id : stands)
        if (P.rng.chance(0.85)) P.on(id, "lamp", max_size(40, 40, 60));
    P.wall(P.rng.chance(0.6) ? "wardrobe" : "cabinet", max_size(210, 70, 240));
    if (P.rng.chance(0.6)) {
        if (auto desk = P.wall("desk", both(max_size(170, 85, 80), flat_top))) {
            if (auto c = P.pick("chair")) P.L.in_front(*desk, *c, float(P.rng.uniform(0.05, 0.15)), true);
            if (P.rng.chance(0.6)) P.on(*desk, "lamp", max_size(40, 40, 60));
        }
    }
    P.radiator_under_window();
    P.corner("plant");
    if (P.rng.chance(0.6)) P.wall(P.rng.chance(0.5) ? "bookshelf" : "shelf");
    if (P.rng.chance(0.5)) P.corner("armchair", max_size(100, 100, 100));
    if (P.rng.chance(0.5)) P.corner("trash can");
    if (P.rng.chance(0.4)) P.corner("plant");
    P.fill_to(10);
}

void living(Planner& P) {
    auto sofa_piece = P.pick("sofa", max_size(240, 100, 100));
    std::optional<int> sofa;
    if (sofa_piece) sofa = P.L.along_walls(*sofa_piece, P.rng, {}, 200);
    if (sofa) {
        const Placed s = P.L.item(*sofa);
        const float w = std::min(120.0f, s.piece.model->size.x * 100 * 0.55f);
        if (auto ct =
                P.src.pick("table", P.rng, max_size(240, 130, 80), glm::vec3(w, 60, 42), "coffee table"))
            if (auto ct_id = (P.L.in_front(*sofa, *ct, float(P.rng.uniform(0.35, 0.5)), false))) {
                if (auto arm = P.pick("armchair", max_size(100, 100, 100))) {
                    std::vector<std::string> used;
                    const Piece second = P.rng.chance(0.6) ? P.variant(*arm, used) : *arm;
                    for (int side : {-1, 1})
                        for (float g : {0.3f, 0.2f, 0.1f})
                            if (P.L.flank(*ct_id, side < 0 ? *arm : second, side, g)) break;
                }
                if (P.rng.chance(0.5)) P.on(*ct_id, "plant", max_size(35, 35, 40));
            }
        // The TV faces the sofa from the opposite wall.
        const int opposite = (s.wall + 2) % 4;
        const float t = s.wall % 2 == 0 ? s.box.center.x : s.box.center.y;
        // The TV stand goes opposite the sofa, shifted along the wall until the TV on it clears the
        // windows (a TV must not stand in front of one).
        auto shelf = P.pick("shelf", flat_top);
        auto tv = P.pick("tv", max_size(shelf ? shelf->model->size.x * 100 : 0, 40, 80));
        int stand = -1; // a plain int: GCC 12 warns falsely about an optional reset in the loop
        for (float dt : {0.0f, 0.4f, -0.4f, 0.8f, -0.8f, 1.2f, -1.2f}) {
            if (!shelf) break;
            const size_t mark = P.L.items().size();
            const auto id = P.L.against_wall(*shelf, opposite, t + dt);
            if (!id) continue;
            if (!tv || P.L.on_top(*id, *tv, P.rng)) {
                stand = *id;
                break;
            }
            P.L.truncate(mark);
        }
        if (stand >= 0)
            if (auto sp = P.pick("speaker"))
                for (int side : {-1, 1})
                    P.L.beside(stand, *sp, side, 0.1f);
    }
    P.wall("bookshelf");
    if (P.rng.chance(0.5)) P.wall("bookshelf");
    P.radiator_under_window();
    P.corner("plant");
    P.corner("plant");
    if (P.rng.chance(0.5)) P.wall("cabinet", max_size(120, 60, 160));
    if (P.rng.chance(0.3)) P.corner("guitar");
    P.fill_to(10);
}

void kitchen(Planner& P) {
    const Room& r = P.L.room();
    // The longest wall without the door carries the cabinet run.
    int run_wall = 0;
    float best = -1;
    for (int w = 0; w < 4; ++w) {
        bool door = false;
        for (const auto& o : r.openings)
            door |= o.wall == w && o.label == "door";
        const float score = r.wall_length(w) - (door ? 10.0f : 0.0f);
        if (score > best) best = score, run_wall = w;
    }
    auto lower = P.pick("kitchen cabinet",
                        [](const CatalogEntry& e) { return e.elevation_cm == 0 && e.size_cm.z < 100; });
    auto upper = P.pick("kitchen cabinet", [](const CatalogEntry& e) { return e.elevation_cm > 100; });
    auto sink = P.pick("sink", [](const CatalogEntry& e) { return e.category == "Kitchen"; });
    std::vector<int> run;
    float t = 0.02f;
    const float len = r.wall_length(run_wall);
    bool sink_done = false;
    while (lower && t < len - 0.6f) {
        const bool put_sink = sink && !sink_done && run.size() == 2;
        const Piece& p = put_sink ? *sink : *lower;
        const float w = p.model->size.x;
        if (t + w > len - 0.02f) break;
        if (auto id = (P.L.against_wall(p, run_wall, t + w / 2))) {
            run.push_back(*id);
            sink_done |= put_sink;
            if (upper && !put_sink && P.rng.chance(0.7)) P.L.against_wall(*upper, run_wall, t + w / 2);
            t += w;
        } else {
            t += 0.1f;
        }
    }
    if (!run.empty()) P.on(run[run.size() > 3 ? 3 : 0], "stove", max_size(60, 60, 10));
    P.wall("refrigerator");
    if (P.rng.chance(0.5)) P.wall("oven", max_size(65, 60, 120));
    // A large table first; a small one when the room is too tight for it.
    std::optional<int> table_id;
    for (float size : {130.0f, 100.0f})
        if (auto table = P.pick("table", max_size(size, size, 80)))
            for (float margin : {0.7f, 0.5f})
                if (!table_id) table_id = P.L.free_spot(*table, P.rng, margin);
    if (table_id)
        if (auto id = table_id) {
            P.chairs_around(*id, P.rng.chance(0.3) ? "stool" : "chair", P.rng.range(2, 4));
            if (P.rng.chance(0.7)) P.on(*id, "cup");
            if (P.rng.chance(0.6)) P.on(*id, "bottle");
            if (P.rng.chance(0.4)) P.on(*id, "plant", max_size(35, 35, 40));
        }
    P.corner("trash can");
    P.corner("plant");
    P.radiator_under_window();
    P.fill_to(10);
}

void office(Planner& P) {
    const int desks = P.rng.range(2, 4);
    auto desk = P.pick("desk", both(max_size(170, 85, 80), flat_top));
    auto chair = P.pick("chair");
    std::vector<std::string> desk_colors, chair_colors;
    for (int i = 0; desk && i < desks; ++i) {
        const Piece d = i == 0 ? *desk : P.variant(*desk, desk_colors);
        auto id = P.L.along_walls(d, P.rng, {}, 120);
        if (!id) continue;
        if (chair) P.L.in_front(*id, i % 2 ? P.variant(*chair, chair_colors) : *chair, 0.08f, true);
        Rng mrng = P.rng.fork(uint64_t(i) + 17);
        P.L.on_top(*id, procedural_piece("monitor", monitor_model(mrng)), P.rng);
        if (P.rng.chance(0.5)) P.on(*id, "lamp", max_size(40, 40, 60));
    }
    P.wall("bookshelf");
    P.wall("cabinet", max_size(120, 70, 160));
    if (P.rng.chance(0.7)) P.wall("whiteboard");
    P.corner("plant");
    P.corner("trash can");
    if (P.rng.chance(0.5)) P.corner("plant");
    P.radiator_under_window();
    P.fill_to(10);
}

void meeting(Planner& P) {
    const Room& r = P.L.room();
    auto table =
        P.pick("table", [](const CatalogEntry& e) { return e.size_cm.x >= 180 && e.size_cm.z < 80; });
    if (table) {
        std::optional<int> id = P.L.add(*table, 0, {r.width / 2, r.depth / 2, 0.0f});
        if (!id) id = P.L.free_spot(*table, P.rng, 0.8f);
        if (id) P.chairs_around(*id, "chair", P.rng.range(6, 8), max_size(60, 65, 110));
    }
    P.wall("whiteboard");
    if (auto shelf = P.pick("shelf", flat_top))
        if (auto sh = (P.L.along_walls(*shelf, P.rng)))
            P.on(*sh, "tv", max_size(shelf->model->size.x * 100, 40, 80));
    P.corner("plant");
    P.corner("plant");
    P.wall("cabinet", max_size(120, 70, 160));
    P.corner("trash can");
    P.radiator_under_window();
    P.fill_to(10);
}

void bathroom(Planner& P) {
    std::optional<int> toilet = P.wall("toilet");
    if (toilet)
        if (auto tp = P.pick("toilet paper dispenser"))
            P.L.beside(*toilet, *tp, P.rng.chance(0.5) ? -1 : 1, 0.15f);
    auto basin = P.wall(P.rng.chance(0.5) ? "bathroom vanity" : "sink",
                        [](const CatalogEntry& e) { return e.category == "Bathroom"; });
    P.corner("shower");
    // Towels in two colours: classes with distractors are what the relational queries need.
    if (auto towel = P.pick("towel")) {
        std::vector<std::string> used;
        for (int i = 0; i < P.rng.range(2, 3); ++i)
            P.L.along_walls(i == 0 ? *towel : P.variant(*towel, used), P.rng);
    }
    P.wall("towel rack");
    auto cab = P.wall("cabinet", both(max_size(70, 65, 100), flat_top));
    for (auto support : {basin, cab})
        if (support) {
            P.on(*support, "bottle");
            if (P.rng.chance(0.6)) P.on(*support, "bottle");
        }
    if (cab) P.on(*cab, "plant", max_size(30, 30, 40));
    P.corner("plant", max_size(70, 70, 120));
    P.corner("trash can");
    P.radiator_under_window();
    P.fill_to(10);
}
} // namespace

Room make_room(const std::string& type, Rng& rng) {
    struct Spec {
        const char* type;
        float w0, w1, d0, d1;
        int windows;
    };
    static const Spec specs[] = {
        {"bedroom", 3.6f, 4.6f, 3.8f, 5.0f, 2}, {"living", 4.6f, 6.0f, 4.2f, 5.5f, 2},
        {"kitchen", 3.4f, 4.6f, 3.6f, 5.0f, 1}, {"office", 4.2f, 6.0f, 4.0f, 6.0f, 2},
        {"meeting", 5.0f, 7.0f, 4.5f, 6.0f, 2}, {"bathroom", 2.6f, 3.4f, 2.8f, 3.6f, 1}};
    for (const auto& s : specs)
        if (type == s.type) {
            Room r;
            r.type = type;
            // Whole centimetres keep the geometry free of float noise in the files.
            r.width = float(std::round(rng.uniform(s.w0, s.w1) * 100.0) / 100.0);
            r.depth = float(std::round(rng.uniform(s.d0, s.d1) * 100.0) / 100.0);
            r.height = 2.6f;
            add_openings(r, rng, s.windows == 1 ? 1 : rng.range(1, s.windows));
            return r;
        }
    throw Error("--room",
                "unknown room type '" + type + "' (bedroom, living, kitchen, office, meeting, bathroom)");
}

int furnish(Layout& layout, PieceSource& src, Rng& rng) {
    Planner P{layout, src, rng};
    const std::string& t = layout.room().type;
    if (t == "bedroom")
        bedroom(P);
    else if (t == "living")
        living(P);
    else if (t == "kitchen")
        kitchen(P);
    else if (t == "office")
        office(P);
    else if (t == "meeting")
        meeting(P);
    else
        bathroom(P);
    return P.count();
}

} // namespace sg::synth
