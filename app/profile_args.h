#pragma once
// --profile and --release-dir -> the profile and, for the release profile, the texts read from the
// user's clone of the release. Read once per command and handed to grounding_options and the agent.
#include "args.h"
#include "option_help.h"
#include "pipeline/profile.h"

#include <memory>
#include <string>

namespace sg::app {

struct ProfileChoice {
    const Profile* profile = &kProfiles[0];
    std::shared_ptr<const ReleaseTexts> release; // set for a profile that reads the release's texts
};

const OptionSection& profile_section();
extern const std::string kProfileHelp;

// dataset ("nr3d", "scanrefer"; empty: nr3d) picks which of the release's scripts the texts come from.
ProfileChoice profile_from_args(const Args& args, const std::string& dataset = "");

} // namespace sg::app
