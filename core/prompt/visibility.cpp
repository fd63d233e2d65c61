#include "prompt/visibility.h"

#include "render/box_geometry.h"
#include "util/scratch_pool.h"
#include "view/point_projector.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sg {

namespace {
struct StampBuffers {
    std::vector<int32_t> projected, visible;
    int64_t next = 0;
};
} // namespace

std::vector<ObjectVisibility> compute_visibility(const Scene& scene, const Camera& camera,
                                                 const DepthImage& depth, const std::vector<int>& ids,
                                                 const VisibilityOptions& opt) {
    std::vector<ObjectVisibility> out;
    const int w = camera.width, h = camera.height;
    // Per-pixel stamps of the last object that counted the pixel: distinct pixels without clearing.
    // The buffers are reused from call to call (each call takes fresh stamp values), so an evaluation
    // does not allocate and fault in two frame-sized arrays for every query or every worker thread.
    static ScratchPool<StampBuffers> pool;
    const auto buffers = pool.lease();
    std::vector<int32_t>& projected_stamp = buffers->projected;
    std::vector<int32_t>& visible_stamp = buffers->visible;
    int64_t& next_stamp = buffers->next;
    const size_t pixels = size_t(w) * h;
    if (projected_stamp.size() < pixels || next_stamp + int64_t(ids.size()) > INT32_MAX) {
        projected_stamp.assign(std::max(pixels, projected_stamp.size()), -1);
        visible_stamp.assign(projected_stamp.size(), -1);
        next_stamp = 0;
    }
    const int32_t first_stamp = int32_t(next_stamp);
    next_stamp += int64_t(ids.size());
    std::vector<glm::ivec2> visible;
    std::vector<glm::vec3> samples;
    const PointProjector project(camera);
    for (size_t k = 0; k < ids.size(); ++k) {
        const Object* o = scene.find(ids[k]);
        if (!o) continue;
        ObjectVisibility v;
        v.id = o->id;
        samples.clear();
        if (opt.use_box_samples || o->point_indices.empty() || scene.points.empty()) {
            samples = box_surface_samples(o->box, 24);
        } else {
            samples.reserve(o->point_indices.size());
            for (uint32_t i : o->point_indices)
                if (i < scene.points.size()) samples.push_back(scene.points.positions[i]);
        }
        visible.clear();
        glm::dvec2 sum(0.0);
        const int32_t stamp = first_stamp + int32_t(k);
        for (const auto& p : samples) {
            if (p.z > opt.clip_z) continue;
            const glm::vec3 q = project(p);
            // Written so that NaN fails (it compares false both ways): int(NaN) as an index crashed.
            if (!(q.z > camera.near_plane && q.x >= 0 && q.y >= 0 && q.x < float(w) && q.y < float(h)))
                continue;
            const int px = int(q.x), py = int(q.y);
            const size_t idx = size_t(py) * w + px;
            if (projected_stamp[idx] != stamp) {
                projected_stamp[idx] = stamp;
                ++v.projected_pixels;
            }
            const float d = depth.meters.empty() ? 0.0f : depth.meters[idx];
            const bool passes = !opt.depth_test || (d > 0.0f && std::fabs(d - q.z) <= opt.depth_tolerance_m);
            if (passes && visible_stamp[idx] != stamp) {
                visible_stamp[idx] = stamp;
                ++v.visible_pixels;
                visible.push_back({px, py});
                sum += glm::dvec2(px + 0.5, py + 0.5);
            }
        }
        if (v.visible_pixels > 0) {
            const glm::vec2 mean(sum / double(v.visible_pixels));
            // Snap to a pixel of the object itself: the mean of an L-shaped sofa may lie on the floor.
            float best = std::numeric_limits<float>::max();
            for (const auto& pix : visible) {
                const glm::vec2 c(float(pix.x) + 0.5f, float(pix.y) + 0.5f);
                const float d2 = glm::dot(c - mean, c - mean);
                if (d2 < best) {
                    best = d2;
                    v.centre = c;
                }
            }
        }
        out.push_back(v);
    }
    return out;
}

} // namespace sg
