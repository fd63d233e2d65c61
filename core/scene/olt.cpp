// SeeGround Object Lookup Table: [{"bbox_id": int, "target": str, "bbox_3d": [cx,cy,cz,dx,dy,dz]}, ...]
#include "scene/io.h"
#include "scene/scene_limits.h"
#include "util/error.h"
#include "util/json_file.h"

#include <cmath>
#include <limits>
#include <set>

namespace sg {

namespace {
Object object_from_json(const nlohmann::json& e, const std::string& ctx) {
    Object o;
    o.id = checked_object_id(require_int(e, "bbox_id", ctx), ctx + ".bbox_id");
    o.label = require_string(e, "target", ctx);
    o.box = checked_box_json(require_field(e, "bbox_3d", ctx), ctx + ".bbox_3d");
    if (const auto it = e.find("score"); it != e.end()) {
        const double score = it->is_number() ? it->get<double>() : NAN;
        if (!std::isfinite(score) || std::abs(score) > std::numeric_limits<float>::max())
            throw Error(ctx + ".score", "expected a finite number (the detector's confidence)");
        o.score = float(score);
    }
    for (auto it = e.begin(); it != e.end(); ++it)
        if (it.key() != "bbox_id" && it.key() != "target" && it.key() != "bbox_3d" && it.key() != "score")
            o.extra[it.key()] = it.value();
    return o;
}

std::vector<Object> objects_from_json(const nlohmann::json& j, const std::string& file) {
    if (!j.is_array()) throw Error(file, "expected a JSON list of objects");
    std::vector<Object> objects;
    std::set<int> ids;
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string ctx = file + "[" + std::to_string(i) + "]";
        objects.push_back(object_from_json(j[i], ctx));
        if (!ids.insert(objects.back().id).second)
            throw Error(ctx + ".bbox_id", "duplicate id " + std::to_string(objects.back().id));
    }
    return objects;
}
} // namespace

std::vector<Object> read_olt(const fs::path& path) {
    return objects_from_json(read_json_file(path), path.string());
}

std::vector<Object> read_olt_text(std::string_view text, const std::string& name) {
    return objects_from_json(parse_json_text(text, name), name);
}

void score_by_listing_order(std::vector<Object>& objects) {
    const float n = float(objects.size());
    for (size_t i = 0; i < objects.size(); ++i)
        if (!objects[i].score) objects[i].score = 1.0f - float(i) / n;
}

void write_olt(const fs::path& path, const std::vector<Object>& objects) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& o : objects) {
        nlohmann::json e = o.extra.is_object() ? o.extra : nlohmann::json::object();
        e["bbox_id"] = o.id;
        e["target"] = o.label;
        e["bbox_3d"] = {o.box.center.x, o.box.center.y, o.box.center.z,
                        o.box.size.x,   o.box.size.y,   o.box.size.z};
        if (o.score) e["score"] = *o.score;
        j.push_back(e);
    }
    write_text_atomic(path, j.dump(1) + "\n");
}

} // namespace sg
