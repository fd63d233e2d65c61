#include "options.h"

#include "agent_args.h"

#include "pipeline/grounding_settings.h"
#include "pipeline/option_limits.h"
#include "scene/io.h"
#include "util/checked_number.h"
#include "util/terminal_text.h"

#include <cstdio>

namespace sg::app {

namespace {
OptionSection grounding_section() {
    OptionSection s{"grounding", setting_options(SettingGroup::Grounding)};
    s.options.push_back({"ranked-olt", "",
                         "the OLT lists a detector's boxes best first (SeeGround's Mask3D tables do): boxes "
                         "without a \"score\" field are scored by that order, and the offline agent trusts "
                         "the early ones more",
                         ""});
    return s;
}

const OptionSection kRenderSection{"rendering", setting_options(SettingGroup::Render)};
const OptionSection kGroundingSection = grounding_section();
const OptionSection kSnapshotSection{
    "snapshot checks (for your CI)",
    {{"reference", "PNG",
      "compare the image with PNG: exit 1 on mismatch and write <name>.diff.png beside the output; a "
      "missing reference is written and reported",
      ""},
     {"threshold", "T", "share of pixels allowed to differ by more than 8 levels",
      number_text(SnapshotMetric{}.threshold)}}};

// Switches that belong to single commands (their usage texts describe them).
const std::set<std::string> kCommandSwitches = {"help", "json", "require-alignment"};

std::set<std::string> all_switches() {
    std::set<std::string> out = kCommandSwitches;
    for (const OptionSection* s : {&kRenderSection, &kGroundingSection, &kSnapshotSection, &agent_section()})
        for (const auto& name : s->switches())
            out.insert(name);
    return out;
}
} // namespace

const std::set<std::string> kRenderOptionNames = kRenderSection.names();
const std::set<std::string> kGroundingOptionNames =
    names({kGroundingSection.names(), profile_section().names()});
const std::set<std::string> kSnapshotOptionNames = kSnapshotSection.names();
const std::set<std::string> kFlagNames = all_switches();
const std::string kRenderHelp = kRenderSection.help();
const std::string kGroundingHelp = kGroundingSection.help();
const std::string kSnapshotHelp = kSnapshotSection.help();

Scene load_scene_for(const Args& args, const std::filesystem::path& path) {
    Scene scene = load_scene(path, LoadOptions{args.flag("require-alignment")});
    if (args.flag("ranked-olt")) score_by_listing_order(scene.objects);
    return scene;
}

std::set<std::string> names(std::initializer_list<std::set<std::string>> groups,
                            std::initializer_list<std::string> extra) {
    std::set<std::string> out(extra);
    for (const auto& g : groups)
        out.insert(g.begin(), g.end());
    out.insert("help");
    return out;
}

void apply_render_options(const Args& a, ViewOptions& view, RenderOptions& render) {
    GroundingOptions o;
    o.view_options = view;
    o.render_options = render;
    apply_settings(a, o);
    view = o.view_options;
    render = o.render_options;
}

GroundingOptions grounding_options(const Args& a, const ProfileChoice* profile) {
    GroundingOptions o;
    // The profile first, then every option given on top of it.
    const ProfileChoice choice = profile ? *profile : profile_from_args(a);
    apply_profile(*choice.profile, choice.release, o);
    apply_settings(a, o);
    return o;
}

int snapshot_check(const Args& a, const ImageRgb& image, const std::filesystem::path& output) {
    const auto ref = a.get("reference");
    if (!ref) return 0;
    SnapshotMetric m;
    m.threshold = a.number_in("threshold", m.threshold, {0, 1, "(a share of pixels)"});
    const auto dir = output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
    const SnapshotResult r = check_snapshot(image, *ref, dir, m);
    std::printf("snapshot: %s\n", r.message.c_str());
    return r.status == SnapshotStatus::Mismatch ? 1 : 0;
}

} // namespace sg::app
