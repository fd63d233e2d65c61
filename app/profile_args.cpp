#include "profile_args.h"

#include "util/terminal_text.h"

namespace sg::app {

const OptionSection& profile_section() {
    static const OptionSection section{
        "profile (one declared set of choices; the README's profile table lists them)",
        {{"profile", "P",
          "project: the project's prompts, 1000 px, framed camera, depth-tested markers on every visible "
          "object, temperature 0, max_tokens 512, marked ids only | release: what SeeGround's public release "
          "sends: its prompt texts and table lines read from --release-dir, 680 px, its camera, markers on "
          "the "
          "matched targets and anchors at their box's top-face centre without a depth test, no ceiling cut, "
          "no temperature or max_tokens, any id accepted as its parse_response reads it | paper: the paper's "
          "1000 px, 0.3 m ceiling cut, its camera pose, every visible object marked after the depth test; "
          "the "
          "project's prompt texts. Options given with a profile override its choices (--size 1000 --profile "
          "release sends the release's texts with a 1000 px image); config.json records the result",
          "project"},
         {"release-dir", "DIR", "your clone of SeeGround's release (the project ships none of its texts)",
          "$SEEGROUND_RELEASE_DIR"}}};
    return section;
}

const std::string kProfileHelp = profile_section().help();

ProfileChoice profile_from_args(const Args& a, const std::string& dataset) {
    ProfileChoice c;
    c.profile = &find_profile(printable(a.get_or("profile", "project")));
    if (c.profile->release_texts) {
        const auto dir = release_dir_from(a.get("release-dir"));
        if (!dir)
            throw Error(
                "--profile " + std::string(c.profile->name),
                "needs --release-dir DIR (your clone of SeeGround's release) or SEEGROUND_RELEASE_DIR");
        c.release = std::make_shared<const ReleaseTexts>(load_release_texts(*dir, dataset));
    } else if (a.get("release-dir")) {
        throw Error("--release-dir", "only the release profile reads it (add --profile release)");
    }
    return c;
}

} // namespace sg::app
