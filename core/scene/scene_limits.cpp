#include "scene/scene_limits.h"

#include "util/checked_number.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace sg {

float checked_coordinate(double value, const std::string& field) {
    return float(check_range(value, {-kMaxCoordinateM, kMaxCoordinateM, "metres"}, field));
}

Box checked_box(const double (&v)[6], const std::string& field) {
    Box b;
    for (int i = 0; i < 3; ++i)
        b.center[i] = checked_coordinate(v[i], field + "[" + std::to_string(i) + "] (centre)");
    for (int i = 0; i < 3; ++i)
        b.size[i] = float(check_range(v[3 + i], {0.0, kMaxBoxSizeM, "metres"},
                                      field + "[" + std::to_string(3 + i) + "] (size)"));
    return b;
}

Box checked_box_json(const nlohmann::json& a, const std::string& field) {
    if (!a.is_array() || a.size() != 6) throw Error(field, "expected [cx,cy,cz,dx,dy,dz]");
    double v[6];
    for (int i = 0; i < 6; ++i) {
        if (!a[i].is_number()) throw Error(field + "[" + std::to_string(i) + "]", "expected a number");
        v[i] = a[i].get<double>();
    }
    return checked_box(v, field);
}

int checked_object_id(int64_t value, const std::string& field) {
    return int(
        check_range(value, {0.0, double(std::numeric_limits<int32_t>::max()), "(an object id)"}, field));
}

} // namespace sg
