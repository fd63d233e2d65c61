#include "run_output.h"

#include "util/json_file.h"
#include "util/terminal_text.h"

namespace sg::app {

void write_trace_artifacts(const GroundingTrace& t, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    if (!t.raw_image.empty()) {
        write_png(dir / "raw.png", t.raw_image);
        write_png(dir / "prompted.png", t.prompted_image);
        write_png(dir / "depth.png", depth_to_image(t.depth));
    }
    // --views N: view k (from 2) as prompted_k.png, raw_k.png, depth_k.png; its camera and markers are
    // in result.json's more_views.
    for (size_t i = 0; i < t.extra_views.size(); ++i) {
        const PromptView& v = t.extra_views[i];
        const std::string k = std::to_string(i + 2);
        write_png(dir / ("prompted_" + k + ".png"), v.prompted_image);
        if (!v.raw_image.empty()) write_png(dir / ("raw_" + k + ".png"), v.raw_image);
        if (!v.depth.meters.empty()) write_png(dir / ("depth_" + k + ".png"), depth_to_image(v.depth));
    }
    write_text_atomic(dir / "spatial_text.txt", t.spatial_text);
    // replace: a query typed as $'\xff', or a folder name, may hold bytes that are not UTF-8.
    write_text_atomic(dir / "result.json",
                      t.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::string describe_answer(const GroundingTrace& t, const Scene& scene) {
    // For the terminal: the label and the error (a server's message) are shown escaped.
    if (!t.predicted_id) return "no answer: " + printable(t.error);
    const Object* o = scene.find(*t.predicted_id);
    return "id " + std::to_string(*t.predicted_id) + " (" + (o ? printable(o->label) : "?") + ")";
}

} // namespace sg::app
