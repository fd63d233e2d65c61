#include "run_output.h"

#include "util/json_file.h"

namespace sg::app {

void write_trace_artifacts(const GroundingTrace& t, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    if (!t.raw_image.empty()) {
        write_png(dir / "raw.png", t.raw_image);
        write_png(dir / "prompted.png", t.prompted_image);
        write_png(dir / "depth.png", depth_to_image(t.depth));
    }
    write_text_atomic(dir / "spatial_text.txt", t.spatial_text);
    write_text_atomic(dir / "result.json", t.to_json().dump(2) + "\n");
}

std::string describe_answer(const GroundingTrace& t, const Scene& scene) {
    if (!t.predicted_id) return "no answer: " + t.error;
    const Object* o = scene.find(*t.predicted_id);
    return "id " + std::to_string(*t.predicted_id) + " (" + (o ? o->label : "?") + ")";
}

} // namespace sg::app
