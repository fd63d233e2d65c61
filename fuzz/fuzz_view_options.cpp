// The command line's camera and view options, and its numeric parsing: a finite, well-formed camera or
// sg::Error, never NaN and never undefined behaviour (a NaN camera made int(NaN) pixel indices).
// Input: one argument per line (e.g. "--rise", "nan"); optionally a line "%%" and then an OLT JSON that
// gives the scene's boxes (default: one 4 x 4 x 3 m room box).
#include "args.h"
#include "scene/io.h"
#include "scene/scene.h"
#include "util/error.h"
#include "view/strategy.h"
#include "view_args.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace {
bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::mat4& m) {
    const float* p = glm::value_ptr(m);
    for (int i = 0; i < 16; ++i)
        if (!std::isfinite(p[i])) return false;
    return true;
}

void check_camera(const sg::Camera& c, const sg::Box& object) {
    if (!finite(c.eye) || !finite(c.target) || !finite(c.up) || !std::isfinite(c.far_plane)) __builtin_trap();
    if (!(c.far_plane > c.near_plane) || !(c.fov_y_deg >= 1.0f && c.fov_y_deg <= 179.0f)) __builtin_trap();
    if (!finite(c.view()) || !finite(c.projection()) || !finite(c.forward()) || !finite(c.true_up()))
        __builtin_trap();
    if (!finite(c.project(object.center))) __builtin_trap();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> argv;
    std::string_view olt;
    for (size_t pos = 0; pos < in.size();) {
        const size_t end = std::min(in.find('\n', pos), in.size());
        const std::string_view line = in.substr(pos, end - pos);
        pos = end + 1;
        if (line == "%%") {
            olt = pos < in.size() ? in.substr(pos) : std::string_view();
            break;
        }
        argv.emplace_back(line);
    }
    try {
        const sg::app::Args args(argv, {"help"});
        // Every option as every kind of number: finite or sg::Error, no undefined cast.
        for (const std::string& a : argv) {
            if (a.rfind("--", 0) != 0) continue;
            const std::string name =
                a.substr(2, a.find('=') == std::string::npos ? std::string::npos : a.find('=') - 2);
            try {
                if (!std::isfinite(args.number_or(name, 0.0))) __builtin_trap();
            } catch (const sg::Error&) {
            }
            try {
                (void)args.int_or(name, 0);
            } catch (const sg::Error&) {
            }
            try {
                if (const auto v = args.get(name); v && !finite(sg::app::parse_vec3(*v, name)))
                    __builtin_trap();
            } catch (const sg::Error&) {
            }
        }
        sg::ViewOptions view;
        sg::app::apply_view_args(args, view);
        sg::Scene scene;
        if (olt.empty()) {
            sg::Object room;
            room.id = 0;
            room.box = {{0.0f, 0.0f, 1.5f}, {4.0f, 4.0f, 3.0f}};
            scene.objects.push_back(room);
        } else {
            scene.objects = sg::read_olt_text(olt, "objects.json");
        }
        if (scene.objects.empty()) return 0;
        const sg::Box bounds = scene.bounds();
        const sg::Box& first = scene.objects.front().box;
        for (const auto s : sg::all_view_strategies())
            check_camera(s == sg::ViewStrategy::QueryAligned
                             ? sg::query_aligned_camera(bounds, bounds.center, first.center, view)
                             : sg::static_camera(s, bounds, view),
                         first);
    } catch (const sg::Error&) {
    }
    return 0;
}
