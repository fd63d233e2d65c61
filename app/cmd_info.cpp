// seeground info SCENE: what a scene holds, as text or JSON.
#include "commands.h"
#include "options.h"
#include "scene/describe.h"
#include "scene/io.h"

#include <cstdio>

namespace sg::app {

int cmd_info(const Argv& argv) {
    const Args a(argv, kFlagNames);
    if (a.flag("help")) {
        std::puts("usage: seeground info SCENE [--json] [--require-alignment]\n\nCounts, bounds, labels with "
                  "counts, memory and the loader's warnings of a scene.\n  --require-alignment  a ScanNet "
                  "scan without axisAlignment in its .txt is an error (default: read unaligned, warn)");
        return 0;
    }
    a.allow_only({"help", "json", "require-alignment"});
    if (a.positional().size() != 1) throw Error("info", "expected one SCENE path");
    const Scene scene = load_scene(a.positional()[0], LoadOptions{a.flag("require-alignment")});
    if (a.flag("json")) {
        std::puts(
            describe_scene_json(scene).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    } else {
        const std::string text = describe_scene(scene); // escaped: no NUL can cut it short
        std::fwrite(text.data(), 1, text.size(), stdout);
    }
    return 0;
}

} // namespace sg::app
