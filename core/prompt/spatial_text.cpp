#include "prompt/spatial_text.h"

#include <algorithm>
#include <cstdio>

namespace sg {

std::string spatial_text(const Scene& scene, const SpatialTextOptions& options) {
    std::string out;
    char line[256];
    for (const auto& o : scene.objects) {
        if (!options.only_ids.empty() &&
            std::find(options.only_ids.begin(), options.only_ids.end(), o.id) == options.only_ids.end())
            continue;
        if (options.positions)
            std::snprintf(line, sizeof line,
                          "id %d: %s, size (w %.2f, l %.2f, h %.2f), centre (%.2f, %.2f, %.2f)\n", o.id,
                          o.label.c_str(), o.box.size.x, o.box.size.y, o.box.size.z, o.box.center.x,
                          o.box.center.y, o.box.center.z);
        else
            std::snprintf(line, sizeof line, "id %d: %s\n", o.id, o.label.c_str());
        out += line;
    }
    return out;
}

} // namespace sg
