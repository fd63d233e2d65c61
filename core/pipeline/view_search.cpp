#include "pipeline/view_search.h"

#include "pipeline/view_probe.h"
#include "pipeline/view_trim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <set>

namespace sg {

namespace {
using Clock = std::chrono::steady_clock;

// How a probe's look is scored, and what a pose pays for straying from the paper's.
struct PoseWeights {
    double candidates = 4.0; // times the share of candidates with probe pixels
    double anchor = 2.0;     // an anchor seen (queries with anchors)
    double size = 1.0;       // candidates' pixels, each saturating at size_px
    double size_px = 12.0;
    double background = 1.0; // times the share of the probe image with nothing drawn
    float turn = 0.6f;       // per 180 degrees of azimuth away from the paper's
    float wide = 0.1f;       // a widened field of view
    float steep = 0.05f;     // the steeper of a family's two pitches
    float paper = -0.15f;    // the paper's own pose (a bonus)
};
constexpr PoseWeights kWeights;

// The search's azimuths (degrees from the paper's) and each family's pitches (degrees down).
constexpr int kAzimuths[] = {0, -35, 35, -70, 70, -110, 110, 180};
constexpr float kInsidePitches[] = {20.0f, 35.0f};
constexpr float kAbovePitches[] = {30.0f, 55.0f};
// A view over the walls that keeps much empty background after its crop is re-aimed steeply along one of
// the room's axes, where the room's rectangle stays a rectangle in the image. Which pitch and which side
// leave least outside the walls depends on the room's outline and the walls' height, so each is tried.
constexpr float kAboveTopPitches[] = {60.0f, 70.0f, 80.0f, 88.0f};
constexpr float kLayoutRoomHeightM = 2.7f;

const Object* find_object(const Scene& s, int id) {
    return s.find(id);
}

glm::vec3 direction(float azimuth, float pitch) {
    return {std::cos(pitch) * std::cos(azimuth), std::cos(pitch) * std::sin(azimuth), -std::sin(pitch)};
}

Camera look_at(const glm::vec3& eye, const glm::vec3& target, float fov, const ViewOptions& o,
               const Box& bounds) {
    Camera c;
    c.eye = eye;
    c.target = target;
    c.fov_y_deg = fov;
    c.width = o.width;
    c.height = o.height;
    const glm::vec3 f = glm::normalize(target - eye);
    c.up = std::abs(f.z) > 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    c.far_plane = 4.0f * glm::length(bounds.size) + 10.0f;
    return c;
}

// Distance back from `centre` along -forward at which every point fits in the frustum with a margin.
float fit_distance(const std::vector<glm::vec3>& points, const glm::vec3& centre, const glm::vec3& forward,
                   float fov_deg, float aspect) {
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 0.0f, 1.0f)));
    const glm::vec3 up = glm::cross(right, forward);
    const float ty = std::tan(glm::radians(fov_deg) * 0.5f) * 0.85f, tx = ty * aspect;
    float d = 1.0f;
    for (const auto& p : points) {
        const glm::vec3 r = p - centre;
        const float along = glm::dot(r, forward);
        d = std::max(
            {d, std::fabs(glm::dot(r, right)) / tx - along, std::fabs(glm::dot(r, up)) / ty - along});
    }
    return d;
}

// Shortens eye = centre - forward * d so the eye stays inside the room's footprint (geometry scenes:
// outside it the walls face the camera from behind).
float clamp_to_footprint(const Box& room, const glm::vec3& centre, const glm::vec3& forward, float d) {
    const glm::vec3 lo = room.min() + glm::vec3(0.15f), hi = room.max() - glm::vec3(0.15f);
    for (int axis = 0; axis < 2; ++axis) {
        const float step = -forward[axis];
        if (std::fabs(step) < 1e-5f) continue;
        const float limit = step > 0 ? hi[axis] : lo[axis];
        const float t = (limit - centre[axis]) / step;
        if (t >= 0.0f) d = std::min(d, t);
    }
    return std::max(d, 0.3f);
}

// Everything the search needs about one query, worked out once.
struct SearchContext {
    explicit SearchContext(const ViewSearchInput& input)
        : in(input), scene(input.scene), shared(shared_probe(scene, input.render)), probe(*shared),
          bounds(probe.scene_bounds), free_space(probe_free_space(scene, probe)), space(*free_space) {}
    const ViewSearchInput& in;
    const Scene& scene;
    std::shared_ptr<const Probe> shared;
    const Probe& probe;
    Box bounds;
    std::shared_ptr<const FreeSpace> free_space;
    const FreeSpace& space;
    std::vector<ProbeTarget> targets;
    std::vector<glm::vec3> corners; // of the candidates' and aimed anchors' boxes: what must be framed
    glm::vec3 centre{0.0f};         // what the poses look at
    glm::vec3 aim{0.0f};            // the paper's look-at point: the aimed anchors' mean
    float ceiling_z = 0.0f;         // an inside eye stays below this
    float aspect = 1.0f;
};

std::vector<ProbeTarget> probe_targets(const Scene& scene, const ViewSearchInput& in, bool boxes) {
    std::vector<ProbeTarget> targets;
    std::set<int> added;
    for (int id : in.candidate_ids)
        if (const Object* o = find_object(scene, id); o && added.insert(id).second)
            targets.push_back(probe_target(scene, *o, true, boxes));
    for (int id : in.anchor_ids)
        if (const Object* o = find_object(scene, id); o && added.insert(id).second)
            targets.push_back(probe_target(scene, *o, false, boxes));
    return targets;
}

SearchContext make_context(const ViewSearchInput& in) {
    const Scene& scene = in.scene;
    SearchContext c(in);
    c.targets = probe_targets(scene, in, c.probe.boxes);
    const std::vector<int> aimed = nearest_anchor_per_label(scene, in.candidate_ids, in.anchor_ids);
    Box focus{};
    bool have_focus = false;
    auto frame = [&](int id) {
        const Object* o = find_object(scene, id);
        if (!o) return;
        focus = have_focus ? focus.united(o->box) : o->box;
        have_focus = true;
        const glm::vec3 lo = o->box.min(), hi = o->box.max();
        for (int i = 0; i < 8; ++i)
            c.corners.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    };
    for (int id : in.candidate_ids)
        frame(id);
    for (int id : aimed)
        frame(id);
    if (!have_focus) focus = c.bounds;
    c.centre = focus.center;
    c.centre.z = std::clamp(c.centre.z, c.bounds.min().z + 0.2f, c.bounds.min().z + 1.5f);
    for (int id : aimed)
        c.aim += find_object(scene, id)->box.center;
    c.aim = aimed.empty() ? c.centre : c.aim / float(aimed.size());
    const float clip = ceiling_clip_z(scene, in.render.ceiling_cut, in.render.ceiling_cut_m);
    // A layout has no ceiling and its boxes' top is the tallest piece of furniture: a room's usual height
    // stands in for it.
    c.ceiling_z =
        std::isfinite(clip) ? clip : std::max(c.bounds.max().z, c.bounds.min().z + kLayoutRoomHeightM);
    c.aspect = float(in.view.width) / float(std::max(1, in.view.height));
    return c;
}

ViewFamily family_of(const SearchContext& c, const glm::vec3& eye) {
    return eye.z < c.ceiling_z ? ViewFamily::Inside : ViewFamily::Above;
}

struct Pose {
    std::string name;
    Camera camera;
    float penalty;
};

// An eye moved toward `toward` until it is in the room's free space and out of every object's box;
// none when no such place is on the way.
std::optional<glm::vec3> settle_eye(const SearchContext& c, glm::vec3 eye, const glm::vec3& toward) {
    if (!c.space.empty()) {
        const auto free = c.space.first_free(eye, toward, toward, FreeSpaceRules{}, 0.85f);
        if (!free) return std::nullopt;
        eye = *free;
    }
    for (int k = 0; k < 6 && inside_any_box(c.scene, eye, 0.05f); ++k)
        eye = toward + (eye - toward) * 0.8f;
    if (inside_any_box(c.scene, eye, 0.05f)) return std::nullopt;
    return eye;
}

Camera paper_camera(const SearchContext& c) {
    ViewOptions paper_options = c.in.view;
    paper_options.placement = Placement::Paper;
    return query_aligned_camera(c.bounds, c.bounds.center, c.aim, paper_options);
}

// The paper's viewing direction, which the search's azimuths turn from.
float paper_azimuth(const SearchContext& c) {
    const Camera paper = paper_camera(c);
    const glm::vec3 d = paper.target - paper.eye;
    return std::hypot(d.x, d.y) > 1e-4f ? std::atan2(d.y, d.x) : std::numbers::pi_v<float> / 2;
}

// The paper's pose, its eye moved into free space along its line of sight (its box check is the paper's
// own business: the pose is otherwise kept as it is).
std::optional<Pose> paper_pose(const SearchContext& c) {
    Camera paper = paper_camera(c);
    if (!c.space.empty()) {
        const auto free = c.space.first_free(paper.eye, paper.target, paper.target, FreeSpaceRules{}, 0.85f);
        if (!free) return std::nullopt;
        paper.eye = *free;
    }
    return Pose{"paper", paper, kWeights.paper};
}

// One pose of a family: look at the centre from azimuth `az` and `pitch` down, far enough back to frame
// the corners (wider when the room or the ceiling does not allow it), the eye settled in free space.
std::optional<Pose> family_pose(const SearchContext& c, ViewFamily family, int deg, float az0,
                                float pitch_deg, bool steep) {
    const float az = az0 + glm::radians(float(deg));
    const glm::vec3 f = direction(az, glm::radians(pitch_deg));
    float fov = c.in.view.fov_y_deg;
    const float want = fit_distance(c.corners, c.centre, f, fov, c.aspect);
    float d = c.probe.boxes ? want : clamp_to_footprint(c.bounds, c.centre, f, want);
    if (family == ViewFamily::Inside) {
        const float headroom = c.ceiling_z - FreeSpaceRules{}.clearance_m - c.centre.z;
        d = std::min(d, std::max(0.3f, headroom / std::sin(glm::radians(pitch_deg))));
    }
    if (d < want * 0.8f) { // the room is too small to step back: look wider instead
        fov = std::min(120.0f, fov + 25.0f);
        d = std::min(fit_distance(c.corners, c.centre, f, fov, c.aspect), d);
    }
    const auto eye = settle_eye(c, c.centre - f * d, c.centre);
    if (!eye || family_of(c, *eye) != family) return std::nullopt;
    const float penalty = kWeights.turn * std::fabs(float(deg)) / 180.0f +
                          (fov > c.in.view.fov_y_deg ? kWeights.wide : 0.0f) +
                          (steep ? kWeights.steep : 0.0f);
    const std::string name =
        to_string(family) + " az" + (deg >= 0 ? "+" : "") + std::to_string(deg) + (steep ? " high" : " low");
    return Pose{name, look_at(*eye, c.centre, fov, c.in.view, c.bounds), penalty};
}

std::vector<Pose> family_poses(const SearchContext& c, ViewFamily family, float az0) {
    std::vector<Pose> poses;
    const auto& pitches = family == ViewFamily::Inside ? kInsidePitches : kAbovePitches;
    for (int deg : kAzimuths)
        for (int k = 0; k < 2; ++k)
            if (auto p = family_pose(c, family, deg, az0, pitches[k], k == 1)) poses.push_back(*p);
    return poses;
}

// A steep look at the same centre along room axis `quarter` (0..3, a quarter turn each) from `pitch_deg`
// down, with the field of view of the pose it stands in for.
std::optional<Pose> top_pose(const SearchContext& c, const Camera& above, int quarter, float pitch_deg) {
    const float az = float(quarter) * std::numbers::pi_v<float> / 2;
    const glm::vec3 f = direction(az, glm::radians(pitch_deg));
    const float d = fit_distance(c.corners, c.centre, f, above.fov_y_deg, c.aspect);
    const auto eye = settle_eye(c, c.centre - f * d, c.centre);
    if (!eye || family_of(c, *eye) != ViewFamily::Above) return std::nullopt;
    const int deg = quarter == 3 ? -90 : 90 * quarter;
    return Pose{"top az" + std::to_string(deg) + " " + std::to_string(int(pitch_deg)) + "deg",
                look_at(*eye, c.centre, above.fov_y_deg, c.in.view, c.bounds), 0.0f};
}

ScoredPose score_look(const SearchContext& c, const Pose& pose, const ProbeLook& look) {
    const int n = int(c.in.candidate_ids.size());
    ScoredPose s;
    s.name = pose.name;
    s.family = family_of(c, pose.camera.eye);
    s.camera = pose.camera;
    s.candidates = n;
    s.background = look.background;
    double size_term = 0.0;
    for (size_t k = 0; k < c.targets.size(); ++k) {
        if (look.seen[k] > 0) s.seen_ids.push_back(c.targets[k].id);
        if (c.targets[k].candidate) {
            s.candidates_seen += look.seen[k] > 0;
            size_term += std::min(1.0, look.seen[k] / kWeights.size_px);
        } else if (look.seen[k] > 0) {
            s.anchor_seen = true;
        }
    }
    const bool has_anchor = !c.in.anchor_ids.empty();
    s.score = kWeights.candidates * (n ? double(s.candidates_seen) / n : 1.0) +
              (has_anchor ? kWeights.anchor * s.anchor_seen : 0.0) +
              kWeights.size * (n ? size_term / n : 0.0) - kWeights.background * look.background -
              pose.penalty;
    s.size_share = n ? size_term / n : 1.0;
    return s;
}

ScoredPose score_pose(const SearchContext& c, const Pose& pose, Renderer& renderer) {
    return score_look(c, pose, probe_look(c.probe, c.targets, pose.camera, renderer));
}

// An above pose whose crop left much empty background, looked at again steeply (kAboveTopPitches, each
// room axis): the look that shows every candidate and anchor the pose showed with the least empty
// background after its own crop, when that is less than the pose's.
std::optional<std::pair<ScoredPose, TrimResult>> top_instead(const SearchContext& c, const ScoredPose& pose,
                                                             const TrimResult& trimmed, Renderer& renderer) {
    if (pose.family != ViewFamily::Above || trimmed.background_after <= kTrimmedBackground)
        return std::nullopt;
    std::optional<std::pair<ScoredPose, TrimResult>> best;
    auto background = [&] { return best ? best->second.background_after : trimmed.background_after; };
    for (float pitch : kAboveTopPitches)
        for (int quarter = 0; quarter < 4 && background() > kTrimmedBackground; ++quarter) {
            const auto top = top_pose(c, pose.camera, quarter, pitch);
            if (!top) continue;
            const ProbeLook look = probe_look(c.probe, c.targets, top->camera, renderer);
            ScoredPose scored = score_look(c, *top, look);
            const std::set<int> seen(scored.seen_ids.begin(), scored.seen_ids.end());
            if (!std::all_of(pose.seen_ids.begin(), pose.seen_ids.end(),
                             [&](int id) { return seen.count(id) > 0; }))
                continue;
            TrimResult top_trimmed = trim_background(c.probe, c.targets, top->camera, look, renderer);
            if (top_trimmed.background_after >= background()) continue;
            scored.name = pose.name + ", re-aimed " + top->name;
            best = std::pair{scored, top_trimmed};
        }
    return best;
}

// Every candidate and (when the query has one) an anchor in view.
bool frames_all(const ScoredPose& p, bool has_anchor) {
    return p.candidates_seen == p.candidates && (!has_anchor || p.anchor_seen);
}

// The first view: the best inside pose that frames everything; the best of all when none does.
int pick_first(const std::vector<ScoredPose>& tried, bool has_anchor) {
    int best = -1, best_inside = -1;
    for (size_t i = 0; i < tried.size(); ++i) {
        const auto& p = tried[i];
        if (best < 0 || p.score > tried[size_t(best)].score) best = int(i);
        if (p.family == ViewFamily::Inside && frames_all(p, has_anchor) &&
            (best_inside < 0 || p.score > tried[size_t(best_inside)].score))
            best_inside = int(i);
    }
    return best_inside >= 0 ? best_inside : best;
}

// Greedily the poses that show the most of what the chosen ones leave unseen.
int pick_next(const std::vector<ScoredPose>& tried, const std::vector<bool>& used,
              const std::vector<ScoredPose>& chosen, const std::set<int>& covered) {
    int best = -1;
    double best_value = -1e9;
    for (size_t i = 0; i < tried.size(); ++i) {
        if (used[i]) continue;
        const auto& p = tried[i];
        int fresh = 0;
        for (int id : p.seen_ids)
            fresh += !covered.count(id);
        // A second view must differ: a near twin of a chosen pose adds nothing for the reader.
        bool twin = false;
        for (const auto& c : chosen)
            twin = twin || glm::dot(glm::normalize(c.camera.target - c.camera.eye),
                                    glm::normalize(p.camera.target - p.camera.eye)) > 0.85f;
        const double value = 10.0 * fresh + p.score - (twin ? 20.0 : 0.0);
        if (value > best_value) best_value = value, best = int(i);
    }
    return best;
}

// finish(pose, chosen so far) crops a pose once it is chosen, before the next one is picked against it.
using FinishPose = std::function<void(ScoredPose&, const std::vector<ScoredPose>&)>;

std::vector<ScoredPose> choose(const std::vector<ScoredPose>& tried, int views, bool has_anchor,
                               const FinishPose& finish) {
    std::vector<ScoredPose> chosen;
    std::vector<bool> used(tried.size(), false);
    std::set<int> covered;
    for (int v = 0; v < std::max(1, views) && v < int(tried.size()); ++v) {
        const int best = v == 0 ? pick_first(tried, has_anchor) : pick_next(tried, used, chosen, covered);
        if (best < 0) break;
        used[size_t(best)] = true;
        covered.insert(tried[size_t(best)].seen_ids.begin(), tried[size_t(best)].seen_ids.end());
        ScoredPose pose = tried[size_t(best)];
        finish(pose, chosen);
        chosen.push_back(std::move(pose));
    }
    return chosen;
}
} // namespace

std::string to_string(ViewFamily family) {
    return family == ViewFamily::Inside ? "inside" : "above";
}

nlohmann::json ViewSearchResult::to_json() const {
    auto pose = [](const ScoredPose& p) {
        return nlohmann::json{{"name", p.name},
                              {"family", to_string(p.family)},
                              {"score", p.score},
                              {"candidates_seen", p.candidates_seen},
                              {"candidates", p.candidates},
                              {"anchor_seen", p.anchor_seen},
                              {"background", p.background},
                              {"eye", {p.camera.eye.x, p.camera.eye.y, p.camera.eye.z}},
                              {"target", {p.camera.target.x, p.camera.target.y, p.camera.target.z}},
                              {"fov_y_deg", p.camera.fov_y_deg}};
    };
    nlohmann::json j = {{"ms", ms},
                        {"family", to_string(family)},
                        {"chosen", nlohmann::json::array()},
                        {"tried", nlohmann::json::array()}};
    for (const auto& p : chosen) {
        j["chosen"].push_back(pose(p));
        j["chosen"].back()["background_in_targets"] = p.background_in_targets;
    }
    for (const auto& p : tried)
        j["tried"].push_back(pose(p));
    return j;
}

std::vector<int> nearest_anchor_per_label(const Scene& scene, const std::vector<int>& candidate_ids,
                                          const std::vector<int>& anchor_ids) {
    glm::vec3 centre(0.0f);
    int n = 0;
    for (int id : candidate_ids)
        if (const Object* o = find_object(scene, id)) centre += o->box.center, ++n;
    if (n == 0) return anchor_ids;
    centre /= float(n);
    std::vector<std::pair<std::string, int>> best; // label -> id
    for (int id : anchor_ids) {
        const Object* o = find_object(scene, id);
        if (!o) continue;
        auto it = std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first == o->label; });
        if (it == best.end()) {
            best.push_back({o->label, id});
        } else if (glm::length(o->box.center - centre) <
                   glm::length(find_object(scene, it->second)->box.center - centre)) {
            it->second = id;
        }
    }
    std::vector<int> kept;
    for (int id : anchor_ids)
        if (std::any_of(best.begin(), best.end(), [&](const auto& b) { return b.second == id; }))
            kept.push_back(id);
    return kept;
}

ViewSearchResult search_query_views(const ViewSearchInput& in, int views, Renderer& renderer) {
    const auto t0 = Clock::now();
    ViewSearchResult result;
    const SearchContext c = make_context(in);
    const bool has_anchor = !in.anchor_ids.empty();
    bool search = true;
    if (const auto paper = paper_pose(c)) {
        const ScoredPose s = score_pose(c, *paper, renderer);
        result.tried.push_back(s);
        // The paper's pose already shows every candidate well and an anchor from inside the room: nothing
        // to search for (the common case, so most queries pay one probe). Several views still look on.
        search =
            views > 1 || s.family != ViewFamily::Inside || !frames_all(s, has_anchor) || s.size_share < 0.75;
    }
    // The high poses are the fallback: probed only when no inside pose shows everything, or for more views.
    const float az0 = paper_azimuth(c);
    for (ViewFamily family : {ViewFamily::Inside, ViewFamily::Above}) {
        const bool framed = std::any_of(result.tried.begin(), result.tried.end(), [&](const ScoredPose& p) {
            return p.family == ViewFamily::Inside && frames_all(p, has_anchor);
        });
        if (!search || (family == ViewFamily::Above && framed && views <= 1)) break;
        for (const Pose& pose : family_poses(c, family, az0))
            result.tried.push_back(score_pose(c, pose, renderer));
    }
    std::vector<ScoredPose> reaimed; // joins `tried` once choose() is done with it
    result.chosen = choose(result.tried, views, has_anchor, [&](ScoredPose& pose, const auto& chosen) {
        TrimResult trimmed = trim_background(c.probe, c.targets, pose.camera, renderer);
        // Only the first view: a further one was picked for the direction it adds.
        if (auto top = chosen.empty() ? top_instead(c, pose, trimmed, renderer) : std::nullopt) {
            reaimed.push_back(top->first);
            pose = top->first;
            trimmed = top->second;
        }
        // A further view cropped into a near twin of an earlier one keeps its own aim.
        for (const auto& earlier : chosen)
            if (glm::dot(trimmed.camera.forward(), earlier.camera.forward()) > 0.85f) return;
        pose.camera = trimmed.camera;
        pose.background = trimmed.background_after;
        pose.background_in_targets = trimmed.background_in_targets;
    });
    result.tried.insert(result.tried.end(), reaimed.begin(), reaimed.end());
    if (!result.chosen.empty()) result.family = result.chosen[0].family;
    result.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return result;
}

} // namespace sg
