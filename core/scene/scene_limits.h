#pragma once
// What a coordinate, a box or an object id may be, checked by every reader (OLT, PLY, scene folder,
// query files) where the value enters. Finite is not enough: a centre of 3e38 plus half a size of 5e37
// overflows to infinity in Box::max(), the scene bounds become infinite, and the camera built from them
// NaN. Limits also keep the sums the engine forms (bounds, far plane, IoU volumes) far from float's range.
#include "scene/box.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>

namespace sg {

// 1000 km: float spacing there is already 6 cm, so nothing further out could be drawn sensibly anyway.
inline constexpr double kMaxCoordinateM = 1e6;
inline constexpr double kMaxBoxSizeM = 1e6;

// Also false for NaN and infinities.
inline bool within_coordinate_limit(const glm::vec3& p) {
    const auto ok = [](float v) { return v >= -kMaxCoordinateM && v <= kMaxCoordinateM; };
    return ok(p.x) && ok(p.y) && ok(p.z);
}

// A coordinate or centre component: finite and |v| <= kMaxCoordinateM.
float checked_coordinate(double value, const std::string& field);
// A box as [cx, cy, cz, dx, dy, dz]: finite centre within range, sizes 0..kMaxBoxSizeM.
Box checked_box(const double (&v)[6], const std::string& field);
// The same from a JSON array of six numbers (OLT bbox_3d, a query's gt_box).
Box checked_box_json(const nlohmann::json& array, const std::string& field);

// Object ids are int (32 bits) throughout the engine; an id outside that range is refused rather than
// truncated (2^40 + 100 would otherwise answer as id 100). Negative ids are refused too: a PLY instance id
// below 0 means "no object", and an answer "Predicted ID: -5" is not read as an id.
int checked_object_id(int64_t value, const std::string& field);

} // namespace sg
