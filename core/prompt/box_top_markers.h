#pragma once
// Markers the release's way: at the centre of the projected top face of each object's box, with no
// depth test and no nudging, so a hidden object is marked through whatever covers it and markers may
// overlap. The project's markers (markers.h) sit on the visible part instead.
#include "prompt/markers.h"
#include "scene/scene.h"
#include "view/camera.h"

#include <vector>

namespace sg {

// For each id (in order): a marker at the mean of the four projected top corners when at least one of
// the box's eight corners lands inside the image and that mean does too. Corners behind the camera
// count as outside; a top face with a corner behind the camera gets no marker (its projection is undefined).
std::vector<Marker> box_top_markers(const Scene& scene, const Camera& camera, const std::vector<int>& ids,
                                    const MarkerStyle& style = {});

} // namespace sg
