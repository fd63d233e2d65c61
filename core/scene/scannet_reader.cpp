// ScanNet scan folder: the cleaned mesh, its over-segmentation, the object aggregation over segments,
// and the axis alignment from the scan's .txt metadata, combined into one axis-aligned Scene.
#include "scene/io.h"
#include "scene/scene_assembly.h"
#include "scene/scene_limits.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/json_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace sg {

namespace {

void require_exists(const fs::path& path, const char* what) {
    if (!fs::exists(path)) throw Error(path.string(), std::string("missing ") + what + " (no such file)");
}

std::string_view trim(std::string_view s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string_view::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Row-major 4x4 from "axisAlignment = m00 m01 ... m33"; none when the scan has no such line (ScanNet v1
// scans and some test scans are released unaligned). A matrix that is not a rotation plus a translation
// in effect (it flattens, mirrors or projects the scan), or a second axisAlignment line, is an error: a
// mirrored scan swaps left and right in every view-dependent description without a word.
std::optional<glm::mat4> read_axis_alignment(const fs::path& txt) {
    require_exists(txt, "scan metadata");
    require_size_at_most(txt, size_t(16) << 20, "ScanNet scan metadata");
    std::ifstream f(txt);
    if (!f) throw Error(txt.string(), "cannot open");
    std::string line;
    std::optional<glm::mat4> found;
    size_t found_line = 0;
    for (size_t n = 1; std::getline(f, line); ++n) {
        const size_t eq = line.find('=');
        if (eq == std::string::npos || trim(std::string_view(line).substr(0, eq)) != "axisAlignment")
            continue;
        if (found)
            throw Error(txt.string() + ": line " + std::to_string(n),
                        "a second axisAlignment (the first is on line " + std::to_string(found_line) +
                            "): which one aligns the scan is unclear");
        const std::string ctx = txt.string() + ": line " + std::to_string(n) + ": axisAlignment";
        std::string_view rest = std::string_view(line).substr(eq + 1);
        std::vector<float> values;
        while (!(rest = trim(rest)).empty()) {
            const size_t len = std::min(rest.find_first_of(" \t"), rest.size());
            float v = 0.0f;
            const auto [end, ec] = std::from_chars(rest.data(), rest.data() + len, v);
            if (ec != std::errc() || end != rest.data() + len || !std::isfinite(v))
                throw Error(ctx, "'" + std::string(rest.substr(0, std::min<size_t>(len, 40))) +
                                     "' is not a finite number");
            values.push_back(v);
            rest.remove_prefix(len);
        }
        if (values.size() != 16)
            throw Error(ctx,
                        "expected 16 numbers (a row-major 4x4 matrix), got " + std::to_string(values.size()));
        if (std::all_of(values.begin(), values.end(), [](float v) { return v == 0.0f; }))
            throw Error(ctx, "is all zeros: it would collapse the scan to a point (a placeholder left "
                             "by an export?)");
        glm::mat4 m(1.0f);
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                m[col][row] = values[row * 4 + col]; // glm is column-major
        // A rotation has determinant 1; near 0 the scan would be flattened onto a plane or a line.
        const float det = glm::determinant(glm::mat3(m));
        if (!(std::fabs(det) > 1e-6f))
            throw Error(ctx, "is singular (determinant of its rotation part " + std::to_string(det) +
                                 "): it would flatten the scan");
        if (det < 0.0f)
            throw Error(ctx, "mirrors the scan (determinant of its rotation part " + std::to_string(det) +
                                 "): left and right would swap");
        if (values[12] != 0.0f || values[13] != 0.0f || values[14] != 0.0f || values[15] != 1.0f)
            throw Error(ctx, "is projective (its last row is not 0 0 0 1): an alignment only rotates "
                             "and moves the scan");
        found = m;
        found_line = n;
    }
    return found;
}

std::vector<int64_t> read_segment_indices(const fs::path& path, size_t vertex_count) {
    require_exists(path, "ScanNet segmentation");
    const auto j = read_json_file(path);
    const auto& seg = require_field(j, "segIndices", path.string());
    if (!seg.is_array()) throw Error(path.string() + ".segIndices", "expected a list of integers");
    if (seg.size() != vertex_count)
        throw Error(path.string() + ".segIndices", "has " + std::to_string(seg.size()) +
                                                       " entries but the mesh has " +
                                                       std::to_string(vertex_count) + " vertices");
    std::vector<int64_t> out(seg.size());
    for (size_t i = 0; i < seg.size(); ++i) {
        if (!seg[i].is_number_integer())
            throw Error(path.string() + ".segIndices[" + std::to_string(i) + "]", "expected an integer");
        out[i] = seg[i].get<int64_t>();
    }
    return out;
}

struct SegGroup {
    int object_id;
    std::string label;
    std::vector<int64_t> segments;
};

struct Aggregation {
    std::vector<SegGroup> groups;
    std::string segments_file; // the segmentation it annotates ("segmentsFile"), empty when not said
};

Aggregation read_aggregation(const fs::path& path) {
    require_exists(path, "ScanNet aggregation");
    const auto j = read_json_file(path);
    const auto& groups = require_field(j, "segGroups", path.string());
    if (!groups.is_array()) throw Error(path.string() + ".segGroups", "expected a list");
    std::vector<SegGroup> out;
    for (size_t i = 0; i < groups.size(); ++i) {
        const std::string ctx = path.string() + ".segGroups[" + std::to_string(i) + "]";
        SegGroup g{checked_object_id(require_int(groups[i], "objectId", ctx), ctx + ".objectId"),
                   require_string(groups[i], "label", ctx),
                   {}};
        const auto& segments = require_field(groups[i], "segments", ctx);
        if (!segments.is_array()) throw Error(ctx + ".segments", "expected a list of integers");
        for (const auto& s : segments) {
            if (!s.is_number_integer())
                throw Error(ctx + ".segments", "expected integers, got " + json_excerpt(s));
            g.segments.push_back(s.get<int64_t>());
        }
        for (const auto& earlier : out)
            if (earlier.object_id == g.object_id)
                throw Error(ctx + ".objectId", "duplicate objectId " + std::to_string(g.object_id));
        out.push_back(std::move(g));
    }
    const auto it = j.find("segmentsFile");
    return {std::move(out), it != j.end() && it->is_string() ? it->get<std::string>() : std::string()};
}

// The scan's annotation: <scan>.aggregation.json, else the _vh_clean one that some downloads carry alone.
fs::path find_aggregation(const fs::path& dir, const std::string& scan) {
    const fs::path primary = dir / (scan + ".aggregation.json");
    const fs::path fallback = dir / (scan + "_vh_clean.aggregation.json");
    if (fs::exists(primary)) return primary;
    if (fs::exists(fallback)) return fallback;
    throw Error(primary.string(),
                "missing ScanNet aggregation (no such file, nor " + fallback.filename().string() + ")");
}

void warn(Scene& scene, std::string message) {
    std::cerr << "warning: " << message << "\n";
    scene.load_warnings.push_back(std::move(message));
}

// Said, not silently absorbed: an object annotated on segments the segmentation does not have (a
// different mesh's annotation), and two objects claiming the same segments (their points and boxes
// would overlap, and either could be "the" answer).
void check_segments(Scene& scene, const fs::path& aggregation, const std::string& segs_name,
                    const std::vector<SegGroup>& groups,
                    const std::unordered_map<int64_t, std::vector<size_t>>& groups_of_segment,
                    const std::vector<int64_t>& segment_of_vertex) {
    const std::unordered_set<int64_t> present(segment_of_vertex.begin(), segment_of_vertex.end());
    for (const auto& g : groups) {
        const auto missing =
            std::count_if(g.segments.begin(), g.segments.end(), [&](int64_t s) { return !present.count(s); });
        // All missing is reported below as "no vertices"; some missing would otherwise pass unsaid.
        if (missing > 0 && size_t(missing) < g.segments.size())
            warn(scene, aggregation.string() + ": object " + std::to_string(g.object_id) + " (" + g.label +
                            "): " + std::to_string(missing) + " of its " + std::to_string(g.segments.size()) +
                            " segments are not in " + segs_name + "; its box covers the rest only");
    }
    std::map<std::pair<size_t, size_t>, size_t> shared; // (group, group) -> segments, in order
    for (const auto& [segment, owners] : groups_of_segment)
        for (size_t i = 1; i < owners.size(); ++i)
            if (owners[i] != owners[0]) ++shared[{owners[0], owners[i]}];
    for (const auto& [pair, n] : shared)
        warn(scene, aggregation.string() + ": objects " + std::to_string(groups[pair.first].object_id) +
                        " (" + groups[pair.first].label + ") and " +
                        std::to_string(groups[pair.second].object_id) + " (" + groups[pair.second].label +
                        ") share " + std::to_string(n) + " segments: both boxes hold those points");
}

} // namespace

Scene read_scannet_folder(const fs::path& dir, const LoadOptions& options) {
    const std::string scan = folder_name(dir);
    const fs::path mesh_path = dir / (scan + "_vh_clean_2.ply");
    require_exists(mesh_path, "ScanNet mesh");
    const fs::path segs_path = dir / (scan + "_vh_clean_2.0.010000.segs.json");
    const fs::path txt_path = dir / (scan + ".txt");
    // Check every companion file before the (slow) mesh parse, so a broken folder fails fast.
    const fs::path aggregation_path = find_aggregation(dir, scan);
    require_exists(segs_path, "ScanNet segmentation");
    const std::optional<glm::mat4> align = read_axis_alignment(txt_path);
    if (!align && options.require_alignment)
        throw Error(txt_path.string(),
                    "no axisAlignment line, and alignment is required "
                    "(--require-alignment): an unaligned scan's floor and walls are tilted");

    Scene scene;
    scene.name = scan;
    scene.source = dir.string();
    if (!align)
        warn(scene, txt_path.string() +
                        ": no axisAlignment line: the scan is read in its own unaligned frame, "
                        "so 'up', the floor and the walls may be tilted and directions off "
                        "(ScanNet v1 and test scans ship so); --require-alignment makes this "
                        "an error");
    if (aggregation_path.filename() != scan + ".aggregation.json")
        warn(scene, dir.string() + ": no " + scan + ".aggregation.json: read the objects from " +
                        aggregation_path.filename().string());

    PlyContent ply = read_ply(mesh_path);
    if (align)
        for (size_t i = 0; i < ply.positions.size(); ++i) {
            auto& p = ply.positions[i];
            p = glm::vec3(*align * glm::vec4(p, 1.0f));
            // The alignment matrix comes from a text file: a huge or NaN entry moves every vertex off the
            // map.
            if (!within_coordinate_limit(p))
                throw Error(txt_path.string(),
                            "axisAlignment moves vertex " + std::to_string(i) +
                                " beyond the coordinate limit (kMaxCoordinateM) or to NaN");
        }
    const auto segment_of_vertex = read_segment_indices(segs_path, ply.positions.size());
    const Aggregation aggregation = read_aggregation(aggregation_path);
    const auto& groups = aggregation.groups;
    const std::string segs_name = segs_path.filename().string();
    // ScanNet names it "scannet.<file>"; the _vh_clean aggregation of a v2 scan annotates the hi-res mesh.
    if (const std::string& named = aggregation.segments_file; !named.empty() && !named.ends_with(segs_name))
        warn(scene, aggregation_path.string() + ": annotates the segments of '" + named + "', read against " +
                        segs_name + ": objects may be missing or wrong");
    scene.points = point_cloud_from(ply);
    scene.mesh = mesh_from(std::move(ply)); // last use of ply

    std::unordered_map<int64_t, std::vector<size_t>> groups_of_segment;
    for (size_t g = 0; g < groups.size(); ++g)
        for (int64_t s : groups[g].segments)
            groups_of_segment[s].push_back(g);
    check_segments(scene, aggregation_path, segs_name, groups, groups_of_segment, segment_of_vertex);
    std::vector<std::vector<uint32_t>> members(groups.size());
    for (size_t v = 0; v < segment_of_vertex.size(); ++v)
        if (auto it = groups_of_segment.find(segment_of_vertex[v]); it != groups_of_segment.end())
            for (size_t g : it->second)
                members[g].push_back(static_cast<uint32_t>(v));

    for (size_t g = 0; g < groups.size(); ++g) {
        if (members[g].empty()) { // happens in real scans: annotations on segments the cleaned mesh lost
            warn(scene, aggregation_path.string() + ": object " + std::to_string(groups[g].object_id) + " (" +
                            groups[g].label + ") has no vertices in the mesh; skipped");
            continue;
        }
        Object o;
        o.id = groups[g].object_id;
        o.label = groups[g].label;
        o.box = bounds_of(scene.points.positions, members[g]);
        o.point_indices = std::move(members[g]);
        scene.objects.push_back(std::move(o));
    }
    return scene;
}

} // namespace sg
