#pragma once
// One case of a finished run grounded again exactly as it ran: with the run's own settings (config.json's
// profile, options and agent), its inputs (the OLT over the scene folders, as `eval --olt/--scenes
// --ranked-olt` named them) and the query's record, then compared with that record field by field.
// `seeground replay`, `figure --results`, the inspector's Results workspace and Python's replay() all
// go through replay_case, so what they show of a run is what ran.
#include "agent/replay_agent.h"
#include "agent/vlm_agent.h"
#include "eval/scene_source.h"
#include "pipeline/pipeline.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sg {

// A run folder (`seeground eval --out DIR`) read back.
struct RecordedRun {
    std::filesystem::path dir, results, config_path;
    nlohmann::json config;
    GroundingOptions options; // the profile's choices, then config.json's "options"
    std::filesystem::path olt, gt_olt;
    std::optional<std::filesystem::path> scenes;
    bool ranked = false;
    std::string agent;                      // config.json's "agent": "offline" or "vlm:<model>"
    nlohmann::json agent_options = nullptr; // the offline agent's scoring overrides, when given
    std::optional<VlmAgentConfig> vlm;      // a VLM run's agent, with no cache and no transcript set
    // false: a results file without the config.json of `eval` (hand-made, imported): its scenes are
    // looked up by name and the options are the fallback's, with whatever config.json does record.
    bool complete = true;
    // The case's scene, read as the run read it (the OLT's objects over the scene folder's geometry).
    // Throws sg::Error naming the paths tried.
    std::function<std::shared_ptr<const Scene>(const std::string& scene_id)> scene;
};

// What a results file without a complete config.json is replayed with.
struct RunFallback {
    GroundingOptions options;
    std::vector<std::filesystem::path> scene_roots;    // tried first (a folder the user named)
    std::vector<std::filesystem::path> shipped_scenes; // tried last, after the run's folder and its scenes/
    bool ranked = false;
};

// The folder or its results.jsonl. Throws sg::Error naming config.json and the field that is missing
// or wrong, or the recorded folder that no longer exists; without a fallback, a missing config.json
// (or one that names no --olt) is an error too.
RecordedRun load_run(const std::filesystem::path& run, const RunFallback* fallback = nullptr);

// The query's final record (a resumed run appends a retried query's new record after the old one: the
// last line with the id is the one the summary counts). Throws sg::Error naming the file and the id.
nlohmann::json final_record(const std::filesystem::path& results_file, const std::string& id);

// The record's parse and chosen id, for the replay agent. `source` says where it was recorded.
RecordedAnswer recorded_answer(const nlohmann::json& record, const std::string& source);

// Where the replay's answer comes from.
enum class ReplayAnswer {
    Recorded, // the record's parse and id (ReplayAgent): no agent runs, every other step does
    Agent,    // the run's agent again: the offline agent, or a VLM answered from its response cache only,
              // else from the run's transcript (no request is sent; neither: the recorded answer, said so)
    Live,     // the run's agent again, a VLM asked anew
};

struct ReplaySettings {
    ReplayAnswer answer = ReplayAnswer::Agent;
    std::filesystem::path cache_dir;       // a VLM run's response cache; empty: default_cache_dir()
    std::filesystem::path transcript_path; // --live: where the new exchanges go; empty: none
};

// One field of the record against the replay: "camera", "marked ids", "answer", ...
struct ReplayField {
    std::string name;
    std::string recorded, replayed; // as text, for the terminal and the inspector
    bool equal = true;
    bool known = true; // false: the record does not hold this field (an older run), not compared
};

struct ReplayedCase {
    nlohmann::json record;
    QueryText query;
    int target_id = -1;
    std::shared_ptr<const Scene> scene;
    GroundingTrace trace;
    std::string answer_source; // what answered: "offline agent", "response cache", "results.jsonl:12" ...
    std::vector<ReplayField> fields;
    [[nodiscard]] bool equal() const; // every known field equal
};

// renderer: null when the run did not render.
ReplayedCase replay_case(const RecordedRun& run, const std::string& id, const ReplaySettings& settings,
                         Renderer* renderer);

// The comparison alone (what replay_case fills in).
std::vector<ReplayField> compare_with_record(const nlohmann::json& record, const GroundingTrace& trace);

// {"equal": bool, "fields": [{"name", "recorded", "replayed", "equal", "known"}], "answer_source"}
nlohmann::json comparison_json(const ReplayedCase& replayed);

} // namespace sg
