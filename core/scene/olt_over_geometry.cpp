// An OLT's objects over a scan's geometry: the setting of SeeGround's evaluation, whose tables (Mask3D
// boxes, predicted labels) name the objects and whose point clouds are the ScanNet scans.
#include "scene/io.h"
#include "scene/scene_assembly.h"

#include <cmath>

namespace sg {

namespace {
bool same_object(const Object& a, const Object& b) {
    constexpr float kTolerance = 1e-3f; // metres: the OLT rounds what the folder computed
    if (a.id != b.id || a.label != b.label) return false;
    for (int k = 0; k < 3; ++k)
        if (std::abs(a.box.center[k] - b.box.center[k]) > kTolerance ||
            std::abs(a.box.size[k] - b.box.size[k]) > kTolerance)
            return false;
    return true;
}
} // namespace

void use_table_objects(Scene& scene, std::vector<Object> table) {
    for (auto& o : table) {
        const Object* own = scene.find(o.id);
        // The folder's own membership (instance ids, annotated segments) is exact; a detector's box only
        // says which points it encloses.
        o.point_indices =
            own && same_object(*own, o) ? own->point_indices : indices_inside(scene.points.positions, o.box);
    }
    scene.objects = std::move(table);
}

} // namespace sg
