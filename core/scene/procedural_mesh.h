#pragma once
// A ScanNet-sized mesh from code: the procedural room with every box face tessellated into a grid of
// small triangles and per-vertex colour noise, so benchmarks and tests get a scan-like triangle count
// (about 300k faces on 150k vertices) and interpolated colours without any data on disk.
#include "scene/scene.h"

namespace sg {

// The procedural room (objects, points at the default density) with its mesh tessellated to about
// `target_faces` triangles.
Scene make_tessellated_room(size_t target_faces = 300000);

} // namespace sg
