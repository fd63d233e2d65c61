#pragma once
// The cheap look the view search takes from a pose before it renders for real: a low-resolution render
// of a thinned copy of the scene (or of its boxes, for layouts), the candidate and anchor samples that
// pass its depth test, and the share of its pixels where nothing was drawn.
#include "render/renderer.h"
#include "scene/scene.h"
#include "view/free_space.h"

#include <memory>
#include <vector>

namespace sg {

struct Probe {
    Scene scene; // thinned points, or the boxes themselves for layout renders
    RenderOptions render;
    bool boxes = false;
    float tolerance_m = 0.15f;
    Box scene_bounds; // the full scene's (one pass over all of its points, so worked out once here)
};

Probe make_probe(const Scene& scene, const RenderOptions& final_render);

// make_probe's result, kept per thread: the last geometry probe a thread made serves the next query on
// the same scene with the same render options. An evaluation asks dozens in a row, and thinning the
// points or sampling a mesh's faces again for each query was a third of the view stage.
std::shared_ptr<const Probe> shared_probe(const Scene& scene, const RenderOptions& final_render);

// The surfaces an eye must keep away from, as the probe draws them: none for a layout (its boxes are
// checked one by one), the geometry below the ceiling cut otherwise. The last grid a thread built is
// kept for the next query on the same scene (an evaluation asks dozens in a row).
std::shared_ptr<const FreeSpace> probe_free_space(const Scene& scene, const Probe& probe);

// One object the probe looks for, with the samples the depth test uses.
struct ProbeTarget {
    int id;
    bool candidate;
    std::vector<glm::vec3> samples;
};

ProbeTarget probe_target(const Scene& scene, const Object& o, bool candidate, bool boxes);

struct ProbeLook {
    std::vector<int> seen;   // visible probe pixels per target
    float background = 0.0f; // share of the probe's pixels with nothing drawn
    int width = 0, height = 0;
    std::vector<bool> empty; // per probe pixel, row-major
    // The probe pixels' rectangle [x0, x1) x [y0, y1) that holds every seen target sample; x0 >= x1 when
    // none was seen.
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    struct Rect {
        int x0, y0, x1, y1;
    };
    std::vector<Rect> rects; // the same, per target (empty where seen is 0)
    // Per target, the probe pixels (row-major indices) its `seen` counts: what a crop keeps of it.
    std::vector<std::vector<int>> seen_pixels;
};

ProbeLook probe_look(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& camera,
                     Renderer& renderer);

bool inside_any_box(const Scene& scene, const glm::vec3& p, float margin);

} // namespace sg
