#include "eval/scene_source.h"

#include "scene/io.h"
#include "util/error.h"

namespace sg {

EvalSceneSource::EvalSceneSource(std::filesystem::path olt_dir,
                                 std::optional<std::filesystem::path> scenes_dir, bool ranked)
    : olt_dir_(std::move(olt_dir)), scenes_dir_(std::move(scenes_dir)), ranked_(ranked) {}

std::shared_ptr<const Scene> EvalSceneSource::load(const std::string& scene_id) const {
    if (scene_id.empty() || scene_id.find('/') != std::string::npos ||
        scene_id.find("..") != std::string::npos)
        throw Error("scene_id '" + scene_id + "'", "not a plain scene name");
    const auto olt = olt_dir_ / (scene_id + ".json");
    if (scenes_dir_ && std::filesystem::is_directory(*scenes_dir_ / scene_id)) {
        auto s = std::make_shared<Scene>(load_scene(*scenes_dir_ / scene_id));
        s->name = scene_id;
        // The OLT names the objects (a detector's boxes must not be swapped for the scan's annotation);
        // the folder brings the geometry, and its own objects only when there is no OLT.
        if (std::filesystem::exists(olt)) {
            std::vector<Object> table = read_olt(olt);
            if (ranked_) score_by_listing_order(table);
            use_table_objects(*s, std::move(table));
        }
        return s;
    }
    if (!std::filesystem::exists(olt)) {
        std::string tried = olt.string();
        if (scenes_dir_) tried = (*scenes_dir_ / scene_id).string() + " nor " + tried;
        throw Error("scene " + scene_id, "no scene folder or OLT (neither " + tried + " exists)");
    }
    auto s = std::make_shared<Scene>();
    s->name = scene_id;
    s->source = olt.string();
    s->objects = read_olt(olt);
    if (ranked_) score_by_listing_order(s->objects);
    return s;
}

std::shared_ptr<const Scene> EvalSceneSource::get(const std::string& scene_id) {
    std::lock_guard lock(mutex_);
    // Loading under the lock keeps each scene read once; OLTs are small, and folder scenes are few.
    auto it = cache_.find(scene_id);
    if (it == cache_.end()) {
        try {
            it = cache_.emplace(scene_id, load(scene_id)).first;
        } catch (const Error& e) {
            it = cache_.emplace(scene_id, std::string(e.what())).first;
        }
    }
    if (auto* msg = std::get_if<std::string>(&it->second)) throw Error(*msg);
    return std::get<std::shared_ptr<const Scene>>(it->second);
}

} // namespace sg
