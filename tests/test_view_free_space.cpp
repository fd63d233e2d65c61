// Eyes in the room's free space on meshes, and the framed view from inside the room: a generated mesh
// room whose bounding-box edge lies just behind a wall (closer than the near plane), and the real
// ScanNet scan when ../shared/scans has it (where some queries fall back to the view from above).
#include "agent/offline_agent.h"
#include "eval/prompt_ceiling.h"
#include "eval/query.h"
#include "eval/result_record.h"
#include "eval/scene_source.h"
#include "irregular_rooms.h"
#include "pipeline/pipeline.h"
#include "pipeline/view_probe.h"
#include "pipeline/view_trim.h"
#include "render/renderer.h"
#include "test_skip.h"
#include "view/free_space.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using namespace sg;

namespace {
QueryText query(const std::string& utterance) {
    return {"q", "test", utterance};
}

// A floor plate `width` wide and 10 m deep ahead of a level eye at 1.2 m, the pieces standing on it,
// with every piece a probe target, as trim_background sees them (no ceiling cut).
struct FloorAhead {
    Scene scene;
    Probe probe;
    std::vector<ProbeTarget> targets;
    Camera level;
};

FloorAhead floor_ahead(SceneBuilder& b, float width, float fov_y_deg) {
    b.add_box(-2, Box{{0.0f, 5.0f, -0.05f}, {width, 10.0f, 0.1f}}, Rgb8(150, 130, 110));
    FloorAhead f;
    f.scene = b.build("floor_ahead", true);
    RenderOptions render;
    render.ceiling_cut = false;
    f.probe = make_probe(f.scene, render);
    for (const Object& o : f.scene.objects)
        f.targets.push_back(probe_target(f.scene, o, true, false));
    f.level.eye = {0.0f, -0.5f, 1.2f};
    f.level.target = {0.0f, 7.0f, 1.2f};
    f.level.fov_y_deg = fov_y_deg;
    f.level.width = f.level.height = 300;
    return f;
}

// A 6 x 4 m mesh room with walls 1 cm thick on x = 0, x = 6, y = 0, y = 4 and a floor that reaches 4 cm
// past them, as a scan's floor runs under its walls: the bounding box's edges lie 3.5-4.5 cm behind the
// walls, inside the 5 cm near plane. A table in the middle, a chair and a cabinet by the walls.
Scene room_with_floor_past_the_walls() {
    SceneBuilder b(600.0f, 3);
    b.add_box(-2, Box{{3.0f, 2.0f, -0.05f}, {6.08f, 4.08f, 0.1f}}, Rgb8(150, 130, 110));
    for (const auto& [from, to] :
         std::vector<std::pair<glm::vec2, glm::vec2>>{{{0.0f, 0.0f}, {6.0f, 0.0f}},
                                                      {{6.0f, 0.0f}, {6.0f, 4.0f}},
                                                      {{6.0f, 4.0f}, {0.0f, 4.0f}},
                                                      {{0.0f, 4.0f}, {0.0f, 0.0f}}}) {
        const glm::vec2 lo = glm::min(from, to), hi = glm::max(from, to);
        const glm::vec3 size(std::max(hi.x - lo.x, 0.01f), std::max(hi.y - lo.y, 0.01f), 3.0f);
        b.add_box(-1, Box{{0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 1.5f}, size}, Rgb8(215, 210, 200));
    }
    test::add_piece(b, 1, "table", {3.0f, 2.0f, 0.4f}, {1.2f, 0.8f, 0.8f}, Rgb8(140, 100, 60));
    test::add_piece(b, 2, "chair", {1.0f, 0.8f, 0.45f}, {0.45f, 0.45f, 0.9f}, Rgb8(200, 60, 50));
    test::add_piece(b, 3, "cabinet", {5.6f, 3.4f, 0.9f}, {0.5f, 0.8f, 1.8f}, Rgb8(90, 140, 90));
    return b.build("room_with_floor_past_the_walls", true);
}

// Distance from p to the nearest wall plane of that room.
float wall_distance(const glm::vec3& p) {
    return std::min({p.x, 6.0f - p.x, p.y, 4.0f - p.y});
}

// Nearest geometry (points and mesh vertices) to p, by brute force: the check the free space must pass.
float nearest_geometry(const Scene& s, const glm::vec3& p, float clip_z) {
    float best = 1e9f;
    auto visit = [&](const glm::vec3& q) {
        if (q.z <= clip_z) best = std::min(best, glm::length(q - p));
    };
    for (const auto& q : s.points.positions)
        visit(q);
    if (s.mesh)
        for (const auto& q : s.mesh->positions)
            visit(q);
    return best;
}

float empty_share(const DepthImage& depth) {
    size_t empty = 0;
    for (float d : depth.meters)
        empty += !(d > 0.0f);
    return depth.meters.empty() ? 1.0f : float(empty) / float(depth.meters.size());
}

bool target_marked(const GroundingTrace& t, int id) {
    const auto c = query_ceiling(t, id);
    return c && c->target_marked.value_or(false);
}

fs::path shared_scans() {
    return fs::path(SG_SOURCE_DIR) / ".." / "shared" / "scans";
}
} // namespace

TEST_CASE("free space: an eye just behind a wall is not free, one inside the room is", "[view][free-space]") {
    const Scene room = room_with_floor_past_the_walls();
    const FreeSpace space(room, ceiling_clip_z(room, true, 0.3f));
    const glm::vec3 look(3.0f, 2.0f, 0.0f);
    CHECK_FALSE(space.free({3.0f, -0.04f, 2.5f}, look, {})); // 4 cm behind the wall y = 0
    CHECK_FALSE(space.free({3.0f, 0.2f, 2.5f}, look, {}));   // in the room, but 20 cm from the wall
    CHECK(space.free({3.0f, 0.45f, 2.5f}, look, {}));
    CHECK_FALSE(space.free({3.0f, -1.0f, 1.0f}, look, {})); // outside the room: no floor under it
    CHECK_FALSE(space.floor_below({3.0f, -1.0f, 1.0f}));
    // The line of sight: the table stands 0.8 m ahead of this eye.
    CHECK_FALSE(space.sight_clear({3.0f, 1.0f, 0.4f}, {3.0f, 4.0f, 0.4f}, 1.0f));
    CHECK(space.sight_clear({3.0f, 1.0f, 1.5f}, {3.0f, 4.0f, 1.5f}, 1.0f));
    // The ceiling cut: nothing above it counts, so a high eye is clear of the walls' tops.
    CHECK(space.clear_around({3.0f, 0.1f, 3.2f}, 0.3f));
}

TEST_CASE("the probe and the free-space grid are made once per scene and render options in a thread",
          "[view][free-space]") {
    const Scene room = room_with_floor_past_the_walls();
    RenderOptions cut;
    cut.ceiling_cut = true;
    const auto probe = shared_probe(room, cut);
    CHECK(shared_probe(room, cut) == probe); // the next query on the same scene
    CHECK(probe_free_space(room, *probe) == probe_free_space(room, *probe));
    RenderOptions no_cut = cut;
    no_cut.ceiling_cut = false;
    const auto other = shared_probe(room, no_cut);
    CHECK(other != probe); // other options: another probe, and another grid for its other cut
    CHECK(probe_free_space(room, *other) != probe_free_space(room, *probe));
    // A layout's probe copies objects a caller may change between queries: never kept.
    RenderOptions boxes = cut;
    boxes.mode = RenderMode::Boxes;
    CHECK(shared_probe(room, boxes) != shared_probe(room, boxes));
}

TEST_CASE("a mesh room whose bounding-box edge lies just behind a wall: static eyes stand in its free space",
          "[view][free-space]") {
    const Scene room = room_with_floor_past_the_walls();
    OfflineAgent agent;
    auto renderer = make_renderer("cpu");
    for (ViewStrategy v :
         {ViewStrategy::Edge2Center, ViewStrategy::Corner2Center, ViewStrategy::Center2Corner})
        for (int corner = 0; corner < 4; ++corner) {
            GroundingOptions o;
            o.view = v;
            o.view_options.width = o.view_options.height = 400;
            o.view_options.corner = corner;
            const auto t = ground(room, query("the table"), agent, o, renderer.get());
            INFO(to_string(v) << " corner " << corner << ": eye (" << t.camera.eye.x << ", " << t.camera.eye.y
                              << ", " << t.camera.eye.z << ")");
            CHECK(wall_distance(t.camera.eye) >= 0.29f);
            CHECK(nearest_geometry(room, t.camera.eye, 2.7f) >= 0.25f);
            CHECK(target_marked(t, 1));
        }
}

TEST_CASE("the framed view looks from inside the room, with little empty background", "[view][framing]") {
    const Scene room = test::l_shaped_room();
    OfflineAgent agent;
    auto renderer = make_renderer("cpu");
    GroundingOptions o;
    o.view_options.width = o.view_options.height = 400;
    const float clip = ceiling_clip_z(room, true, o.render_options.ceiling_cut_m);
    for (const char* utterance : {"the table", "the chair next to the lamp", "the bed near the nightstand"}) {
        const auto t = ground(room, query(utterance), agent, o, renderer.get());
        INFO(utterance << ": eye z " << t.camera.eye.z << ", ceiling cut at " << clip);
        CHECK(t.view_family == "inside");
        CHECK(t.to_json()["view_family"] == "inside");
        CHECK(t.view_search["family"] == "inside");
        CHECK(t.camera.eye.z < clip);
        // Cropped to what shows something: the strip above the cut walls mostly goes (measured 5-9 %
        // left here, against a fifth to a third of the uncropped pose's probe).
        const auto& chosen = t.view_search["chosen"][0];
        float uncropped = 1.0f;
        for (const auto& p : t.view_search["tried"])
            if (p["name"] == chosen["name"]) uncropped = p["background"].get<float>();
        CHECK(empty_share(t.depth) <= 0.10f);
        CHECK(chosen["background"].get<float>() <= std::max(0.04f, 0.6f * uncropped));
        CHECK(target_marked(t, t.candidate_ids.front()));
    }
}

TEST_CASE("a view short of height is cropped toward the floor, not the empty band above it",
          "[view][framing]") {
    // A floor plate 10 m deep ahead of a level eye: the upper part of the image shows nothing, and what
    // does show (the floor, two boxes far left and right on it) is a window wider than 2:1.
    SceneBuilder b(60.0f, 3);
    test::add_piece(b, 1, "box", {-2.2f, 4.0f, 0.2f}, {0.4f, 0.4f, 0.4f}, Rgb8(200, 60, 50));
    test::add_piece(b, 2, "box", {2.2f, 4.0f, 0.2f}, {0.4f, 0.4f, 0.4f}, Rgb8(60, 90, 160));
    const auto [floor, probe, targets, level] = floor_ahead(b, 20.0f, 60.0f);
    auto renderer = make_renderer("cpu");

    const TrimResult trimmed = trim_background(probe, targets, level, *renderer);
    INFO("background " << trimmed.background_before << " -> " << trimmed.background_after << ", forward z "
                       << trimmed.camera.forward().z << ", " << trimmed.camera.width << " x "
                       << trimmed.camera.height);
    CHECK(trimmed.background_before > 0.4f);
    // Growing the window to 2:1 inside the image would take back the empty rows above the floor's far
    // edge; growing it toward the floor turns the camera down and keeps the picture full.
    CHECK(trimmed.background_after <= 0.08f);
    CHECK(trimmed.camera.forward().z < -0.1f);
    CHECK(trimmed.camera.width <= 2 * trimmed.camera.height + 1);
    const ProbeLook look = probe_look(probe, targets, trimmed.camera, *renderer);
    CHECK(look.seen[0] > 0);
    CHECK(look.seen[1] > 0);
}

TEST_CASE("a crop cuts into a tall target, keeping most of it, when the targets' window is half empty",
          "[view][framing]") {
    // A level eye over a floor plate: a pole 4 m tall on the left rises far into the empty band above the
    // floor's far edge, a low box sits on the right. The window that holds both whole is about half
    // empty (the band right of the pole's top); cutting off part of the pole's top leaves less.
    SceneBuilder b(60.0f, 3);
    test::add_piece(b, 1, "pole", {-1.5f, 4.0f, 2.0f}, {0.4f, 0.4f, 4.0f}, Rgb8(200, 60, 50));
    test::add_piece(b, 2, "box", {1.5f, 4.0f, 0.2f}, {0.4f, 0.4f, 0.4f}, Rgb8(60, 90, 160));
    const auto [scene, probe, targets, level] = floor_ahead(b, 8.0f, 70.0f);
    auto renderer = make_renderer("cpu");
    const ProbeLook before = probe_look(probe, targets, level, *renderer);
    REQUIRE(before.seen[0] > 0);
    REQUIRE(before.seen[1] > 0);

    const TrimResult trimmed = trim_background(probe, targets, level, *renderer);
    const ProbeLook after = probe_look(probe, targets, trimmed.camera, *renderer);
    INFO("background " << trimmed.background_before << " -> " << trimmed.background_after
                       << ", in the targets' window " << trimmed.background_in_targets << ", "
                       << trimmed.camera.width << " x " << trimmed.camera.height << ", pole rows "
                       << before.rects[0].y1 - before.rects[0].y0 << " of " << before.height << " -> "
                       << after.rects[0].y1 - after.rects[0].y0 << " of " << after.height);
    CHECK(trimmed.background_before > 0.4f);
    // Measured 0.31; the crop that keeps the pole whole (the one before this rule) leaves 0.50.
    CHECK(trimmed.background_after <= 0.4f);
    CHECK(after.seen[0] > 0);
    CHECK(after.seen[1] > 0);
    // The pole is cut, not dropped: what is left of it spans about half the picture's height (measured
    // 65 of 118 probe rows; 63 of 92 whole).
    CHECK(float(after.rects[0].y1 - after.rects[0].y0) >= 0.45f * float(after.height));
}

TEST_CASE("a view from above that its crop leaves nearly full keeps its own aim", "[view][framing]") {
    // A 10 m square room split into four by walls as tall as its own, a chair in each quarter: no eye
    // below the cut ceiling sees more than its own quarter, so the view comes from above the walls, where
    // its crop cuts the rest; the steep re-aim (a real scan's, below) is only for what a crop cannot fix.
    SceneBuilder b(200.0f, 5);
    b.add_box(-2, Box{{5.0f, 5.0f, -0.05f}, {10.0f, 10.0f, 0.1f}}, Rgb8(150, 130, 110));
    test::add_wall(b, {0.0f, 0.0f}, {10.0f, 0.0f});
    test::add_wall(b, {10.0f, 0.0f}, {10.0f, 10.0f});
    test::add_wall(b, {10.0f, 10.0f}, {0.0f, 10.0f});
    test::add_wall(b, {0.0f, 10.0f}, {0.0f, 0.0f});
    test::add_wall(b, {5.0f, 0.0f}, {5.0f, 10.0f});
    test::add_wall(b, {0.0f, 5.0f}, {10.0f, 5.0f});
    const glm::vec2 quarters[4] = {{2.5f, 2.5f}, {7.5f, 2.5f}, {7.5f, 7.5f}, {2.5f, 7.5f}};
    for (int i = 0; i < 4; ++i)
        test::add_piece(b, i + 1, "chair", {quarters[i].x, quarters[i].y, 0.45f}, {0.45f, 0.45f, 0.9f},
                        Rgb8(200, 60, 50));
    const Scene room = b.build("four_corners", true);
    OfflineAgent agent;
    auto renderer = make_renderer("cpu");
    GroundingOptions o;
    o.view_options.width = o.view_options.height = 300;
    const auto t = ground(room, query("the chair"), agent, o, renderer.get());
    const auto& chosen = t.view_search["chosen"][0];
    INFO("family " << t.view_family << ", chosen " << chosen["name"] << ", background "
                   << chosen["background"] << ", empty " << empty_share(t.depth));
    CHECK(t.view_family == "above");
    CHECK(chosen["background"].get<float>() <= kTrimmedBackground);
    CHECK(chosen["name"].get<std::string>().find("re-aimed") == std::string::npos);
    CHECK(empty_share(t.depth) <= 0.08f);
    for (int id = 1; id <= 4; ++id)
        CHECK(target_marked(t, id));
}

TEST_CASE("on the real scan, edge2center's eye leaves the wall and the views mark their targets",
          "[view][free-space][scans]") {
    const fs::path scans = shared_scans();
    const fs::path dataset = test::shared_datasets() / "scenes" / "scene0000_00";
    if (!fs::exists(scans / "scene0000_00") || !fs::exists(dataset / "queries.jsonl"))
        SG_SKIP_TEST("../shared/scans/scene0000_00 or its dataset not present");
    const fs::path olt = fs::temp_directory_path() / "sg_test_scan_olt";
    fs::create_directories(olt);
    fs::copy_file(dataset / "objects.json", olt / "scene0000_00.json", fs::copy_options::overwrite_existing);
    EvalSceneSource source(olt, scans);
    const auto scene = source.get("scene0000_00");
    REQUIRE(scene->mesh);
    OfflineAgent agent;
    auto renderer = make_renderer("cpu");

    // The case: the bounding box's edge is 4.2 cm behind the wall.
    const float clip = ceiling_clip_z(*scene, true, 0.3f);
    for (int corner = 0; corner < 4; ++corner) {
        GroundingOptions o;
        o.view = ViewStrategy::Edge2Center;
        o.view_options.corner = corner;
        const auto t =
            ground(*scene, query("Choose the full height set of cabinets by the door next to the fridge."),
                   agent, o, renderer.get());
        INFO("corner " << corner << ": eye (" << t.camera.eye.x << ", " << t.camera.eye.y << ", "
                       << t.camera.eye.z << ")");
        CHECK(nearest_geometry(*scene, t.camera.eye, clip) >= 0.25f);
        CHECK(t.markers.size() >= 3);
    }

    // The ceiling of issue #32's goals over the scan's queries.
    std::map<ViewStrategy, int> marked;
    int total = 0, query_all = 0, query_anchor = 0, with_anchor = 0, inside = 0, reaimed = 0;
    std::vector<float> inside_background, above_background, background;
    for (const auto& q : read_queries_jsonl(dataset / "queries.jsonl")) {
        ++total;
        for (ViewStrategy v : all_view_strategies()) {
            GroundingOptions o;
            o.view = v;
            const auto t = ground(*scene, q.text, agent, o, renderer.get());
            const auto c = query_ceiling(t, q.truth.target_id);
            REQUIRE(c);
            marked[v] += c->target_marked.value_or(false);
            if (v != ViewStrategy::QueryAligned) continue;
            query_all += c->all_candidates_marked();
            if (c->anchor_marked) ++with_anchor, query_anchor += *c->anchor_marked;
            inside += t.view_family == "inside";
            reaimed += t.view_search["chosen"][0]["name"].get<std::string>().find("re-aimed top") !=
                       std::string::npos;
            background.push_back(empty_share(t.depth));
            (t.view_family == "inside" ? inside_background : above_background).push_back(background.back());
        }
    }
    REQUIRE(total > 0);
    REQUIRE(!inside_background.empty());
    std::sort(inside_background.begin(), inside_background.end());
    const float inside_median = inside_background[inside_background.size() / 2];
    auto mean = [](const std::vector<float>& v) {
        float m = 0.0f;
        for (float b : v)
            m += b / float(std::max<size_t>(1, v.size()));
        return m;
    };
    const float mean_background = mean(background), mean_above = mean(above_background);
    const float max_above =
        above_background.empty() ? 0.0f : *std::max_element(above_background.begin(), above_background.end());
    auto pct = [&](int n, int of) { return 100.0 * n / std::max(1, of); };
    INFO("query " << pct(marked[ViewStrategy::QueryAligned], total) << " / " << pct(query_all, total) << " / "
                  << pct(query_anchor, with_anchor) << " %, inside " << inside << " of " << total
                  << ", edge2center " << pct(marked[ViewStrategy::Edge2Center], total) << " %, corner2center "
                  << pct(marked[ViewStrategy::Corner2Center], total) << " %, bev "
                  << pct(marked[ViewStrategy::BirdsEye], total) << " %, empty background: mean "
                  << mean_background << ", inside views' median " << inside_median << ", above views' mean "
                  << mean_above << ", max " << max_above);
    CHECK(pct(marked[ViewStrategy::QueryAligned], total) >= 96.0);
    CHECK(pct(query_all, total) >= 90.0);
    CHECK(pct(query_anchor, with_anchor) >= 97.0);
    CHECK(inside * 2 > total); // from inside the room, most of the time (6 of 25 before)
    CHECK(inside < total);     // and from above where no inside pose shows every cabinet of a kitchen
    // Edge2Center marked no target when its eye stood in the wall, and 48 % from edge 0 once it left it:
    // that wall holds most of the targets, outside any frustum aimed at the room's centre from it. The
    // edge that shows most of the scene's objects (static_pose) marks 64 %.
    CHECK(pct(marked[ViewStrategy::Edge2Center], total) >= 60.0);
    CHECK(pct(marked[ViewStrategy::Corner2Center], total) >= 60.0);
    CHECK(pct(marked[ViewStrategy::BirdsEye], total) >= 60.0);
    // Empty background: half of every framed view before (the room seen from 4.5-7 m up).
    CHECK(inside_median <= 0.05f);
    // Views from above re-aimed steeply along a room axis when their crop still holds much background,
    // at the pitch and side that leave least, and crops that take no margin into empty space: mean 0.15
    // -> 0.05, above-family views' mean 0.29 -> 0.08 (0.12 and worst 0.19 with one 80-degree look along
    // the nearest axis; 0.08 and worst 0.11 with the best of 16 steep looks). Crops that may cut into a
    // target when the window that holds them all is too empty (a room outline that is not a rectangle, a
    // curtain's top against the band above its wall): mean 0.05 -> 0.03, above mean 0.04, worst 0.06, of
    // which holes in the scan about 0.02.
    CHECK(mean_background <= 0.04f);
    CHECK(mean_above <= 0.06f);
    CHECK(max_above <= 0.08f);
    CHECK(reaimed >= 1); // all 7 views from above, measured
}

TEST_CASE("the ceiling summary splits the framed views by family", "[ceiling][framing]") {
    auto record = [](const char* family, bool target) {
        return nlohmann::json{{"id", "q"},
                              {"dataset", "nr3d"},
                              {"view_family", family},
                              {"ceiling",
                               {{"target_marked", target},
                                {"all_candidates_marked", target},
                                {"anchor_marked", nullptr},
                                {"markers", 3},
                                {"overlapping_markers", 0}}}};
    };
    const auto s = summarize_ceiling(
        records_from_json({record("inside", true), record("inside", false), record("above", true)}, "test"));
    CHECK(s["splits"]["framed inside"]["queries"] == 2);
    CHECK(s["splits"]["framed inside"]["target_marked"].get<double>() == Approx(50.0));
    CHECK(s["splits"]["framed above"]["target_marked"].get<double>() == Approx(100.0));
}
