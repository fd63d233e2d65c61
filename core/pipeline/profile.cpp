#include "pipeline/profile.h"

#include "util/error.h"

namespace sg {

namespace {
const GroundingOptions kDefaults;
const VlmAgentConfig kAgentDefaults;
} // namespace

// The README's profile table explains each difference; keep the two in step.
const std::array<Profile, 3> kProfiles = {{
    // The project's own choices are the options' defaults, read from the structs that declare them.
    {.name = "project",
     .summary = "the project's own prompts and choices",
     .image_side = kDefaults.view_options.width,
     .ceiling_cut = kDefaults.render_options.ceiling_cut,
     .ceiling_cut_m = kDefaults.render_options.ceiling_cut_m,
     .placement = kDefaults.view_options.placement,
     .markers = kDefaults.markers,
     .marker_placement = kDefaults.marker_placement,
     .depth_test = kDefaults.fam,
     .release_texts = false,
     .sampling = true,
     .answer = AnswerRule::MarkedIds,
     .corrective_turns = kAgentDefaults.corrective_turns,
     .image_url_type = ""},
    {.name = "release",
     .summary = "what SeeGround's public release sends, its texts read from --release-dir",
     .image_side = 680,
     .ceiling_cut = false,
     .ceiling_cut_m = 0.3f,
     .placement = Placement::Release,
     .markers = Scope::CandidatesAndAnchors,
     .marker_placement = MarkerPlacement::BoxTop,
     .depth_test = false,
     .release_texts = true,
     .sampling = false,
     .answer = AnswerRule::ReleaseAnyId,
     .corrective_turns = 0,
     .image_url_type = "image"},
    // What the paper leaves open (prompt texts, sampling, the answer rule) is the project's choice.
    {.name = "paper",
     .summary = "what the paper describes (with the project's prompt texts)",
     .image_side = 1000,
     .ceiling_cut = true,
     .ceiling_cut_m = 0.3f,
     .placement = Placement::Paper,
     .markers = Scope::All,
     .marker_placement = MarkerPlacement::VisiblePart,
     .depth_test = true,
     .release_texts = false,
     .sampling = true,
     .answer = AnswerRule::MarkedIds,
     .corrective_turns = 1,
     .image_url_type = ""},
}};

const Profile& find_profile(const std::string& name) {
    std::string known;
    for (const auto& p : kProfiles) {
        if (name == p.name) return p;
        known += (known.empty() ? "" : ", ") + std::string(p.name);
    }
    throw Error("--profile", "unknown profile '" + name + "' (known: " + known + ")");
}

namespace {
void require_texts(const Profile& p, const std::shared_ptr<const ReleaseTexts>& release) {
    if (p.release_texts && !release)
        throw Error("--profile " + std::string(p.name),
                    "needs the release's texts: --release-dir DIR (your clone of SeeGround's release) or "
                    "SEEGROUND_RELEASE_DIR");
}
} // namespace

void apply_profile(const Profile& p, const std::shared_ptr<const ReleaseTexts>& release,
                   GroundingOptions& o) {
    require_texts(p, release);
    o.profile = p.name;
    o.view_options.width = o.view_options.height = p.image_side;
    o.view_options.placement = p.placement;
    o.render_options.ceiling_cut = p.ceiling_cut;
    o.render_options.ceiling_cut_m = p.ceiling_cut_m;
    o.markers = p.markers;
    o.marker_placement = p.marker_placement;
    o.fam = p.depth_test;
    o.text = Scope::All;
    o.views = 1;
    if (p.release_texts)
        o.table_format = std::shared_ptr<const TableFormat>(release, &release->table);
    else
        o.table_format.reset();
}

void apply_profile(const Profile& p, const std::shared_ptr<const ReleaseTexts>& release, VlmAgentConfig& c) {
    require_texts(p, release);
    const VlmAgentConfig defaults;
    if (p.release_texts) {
        c.parse_template = release->parse;
        c.choose_template = release->choose;
    } else {
        c.parse_template.reset();
        c.choose_template.reset();
    }
    c.chat.temperature = p.sampling ? defaults.chat.temperature : std::nullopt;
    c.chat.max_tokens = p.sampling ? defaults.chat.max_tokens : 0;
    c.retry_max_tokens = 4 * c.chat.max_tokens;
    c.answer_rule = p.answer;
    c.raw_prompt_values = p.release_texts;
    c.corrective_turns = p.corrective_turns;
    c.image.url_media_type = p.image_url_type;
}

} // namespace sg
