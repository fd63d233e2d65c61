#pragma once
// A profile is one declared set of the choices that decide what a VLM is sent and how its answer is
// read: image size, ceiling cut, camera placement, whose markers and where, the depth test, the table
// and prompt texts, the sampling parameters and the answer rule. kProfiles declares the three; every
// command takes one with --profile, and options given with it override its choices.
//   project  the project's own choices (the default)
//   release  what SeeGround's public release sends (its texts read from the user's clone of it)
//   paper    what the paper describes (its prompt texts are not published: the project's are used)
#include "agent/vlm_agent.h"
#include "pipeline/pipeline.h"
#include "vlm/release_texts.h"

#include <array>
#include <memory>
#include <string>

namespace sg {

struct Profile {
    const char* name;
    const char* summary;
    int image_side;   // square image, pixels
    bool ceiling_cut; // remove the top ceiling_cut_m of the scene
    float ceiling_cut_m;
    Placement placement; // query-aligned camera
    Scope markers;       // all visible objects, or candidates and anchors only
    MarkerPlacement marker_placement;
    bool depth_test;    // markers only on what passes the depth test (Fusion Alignment)
    bool release_texts; // prompts and table line read from the release's clone; else data/prompts
    bool sampling;      // the project's temperature and max_tokens in the request; else left out
    AnswerRule answer;
    int corrective_turns;       // follow-ups after an unusable id
    const char* image_url_type; // the data URL's media type; "": the PNG's own (image/png)
};

extern const std::array<Profile, 3> kProfiles;

// sg::Error naming --profile and the known names when there is no such profile.
const Profile& find_profile(const std::string& name);

// The profile's choices written over options; release must be loaded when profile.release_texts.
void apply_profile(const Profile& profile, const std::shared_ptr<const ReleaseTexts>& release,
                   GroundingOptions& options);
void apply_profile(const Profile& profile, const std::shared_ptr<const ReleaseTexts>& release,
                   VlmAgentConfig& config);

} // namespace sg
