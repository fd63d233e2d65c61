#pragma once
// Crops a chosen pose to the part of its image that shows something: the window of the probe that is
// not empty background (above a room's cut walls, past the scan's edge) becomes the view, by turning the
// camera toward the window's centre and cutting its image to the window's size at the same focal
// length (so a view may come out wider than tall, 2:1 at most), while everything the pose showed stays
// in view, with a margin except where the margin would be empty (a target that shows only a few probe
// pixels keeps its margin all round); when even the window that holds every target whole stays too
// empty, edge lines emptier than the window are cut off as long as every target keeps three quarters of
// its probe pixels. The window is then drawn with its longer side at the asked size.
#include "pipeline/view_probe.h"

namespace sg {

struct TrimResult {
    Camera camera;
    float background_before = 0.0f;
    float background_after = 0.0f;
    // The empty share of the smallest window holding every seen target: what no crop that keeps them
    // all whole can go below (the candidates of a query may span a room whose outline is not a
    // rectangle).
    float background_in_targets = 0.0f;
};

// The share of empty probe pixels a view is cropped down to, when its targets allow.
inline constexpr float kTrimmedBackground = 0.04f;

// max_background: the share of empty probe pixels the view may keep. The pose's seen targets (probe
// pixels > 0) must stay seen, or the last camera that kept them is returned.
TrimResult trim_background(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& camera,
                           Renderer& renderer, float max_background = kTrimmedBackground);
// The same, from the camera's probe look when the caller has it already.
TrimResult trim_background(const Probe& probe, const std::vector<ProbeTarget>& targets, const Camera& camera,
                           ProbeLook look, Renderer& renderer, float max_background = kTrimmedBackground);

} // namespace sg
