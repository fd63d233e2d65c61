// `seeground eval --queries FILE --olt DIR [--limit N] [--out results.jsonl] [--match id|iou] [--resume]
//                 [--agent-options scoring.json]`
// Runs the offline agent over a query file against boxes-only scenes (DIR/<scene_id>.json, loaded
// once each), writes one JSON line per query as it finishes and prints the accuracy by split.
#include "commands.h"

#include "agent/offline_agent.h"
#include "args.h"
#include "eval/metrics.h"
#include "eval/query.h"
#include "options.h"
#include "pipeline/pipeline.h"
#include "render/renderer.h"
#include "scene/io.h"
#include "util/json_file.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

namespace sg::app {

namespace {
Scene load_olt_scene(const std::filesystem::path& dir, const std::string& scene_id) {
    Scene s;
    s.name = scene_id;
    s.source = (dir / (scene_id + ".json")).string();
    s.objects = read_olt(s.source);
    return s;
}

std::set<std::string> finished_ids(const std::string& path) {
    std::set<std::string> done;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        try {
            done.insert(nlohmann::json::parse(line).at("id").get<std::string>());
        } catch (const std::exception&) {
            // a half-written last line from a killed run: that query runs again
        }
    }
    return done;
}

nlohmann::json record(const LabeledQuery& q, const GroundingTrace& t, const Prediction& p) {
    nlohmann::json j = p.to_json();
    j["dataset"] = q.truth.dataset;
    j["utterance"] = q.text.utterance;
    j["target_id"] = q.truth.target_id;
    j["target_label"] = q.truth.target_label;
    j["parse"] = {{"target", t.parse.target}, {"anchors", t.parse.anchors}, {"details", t.parse.details}};
    j["target_labels"] = t.target_labels;
    j["candidate_ids"] = t.candidate_ids;
    j["anchor_ids"] = t.anchor_ids;
    j["pseudo_anchor"] = t.pseudo_anchor;
    for (const auto& e : t.exchanges)
        if (e.stage == "choose") j["choose"] = e.meta;
    j["error"] = t.error;
    j["times_ms"] = t.to_json()["times_ms"];
    return j;
}
} // namespace

int cmd_eval(const Argv& argv) {
    std::set<std::string> flags = kFlagNames;
    flags.insert({"resume", "render"});
    const Args args(argv, flags);
    args.allow_only(names({kRenderOptionNames, kGroundingOptionNames},
                          {"queries", "olt", "limit", "out", "match", "resume", "agent-options", "render"}));
    const auto queries_path = args.get("queries");
    const auto olt_dir = args.get("olt");
    if (!queries_path || !olt_dir)
        throw Error("eval",
                    "usage: seeground eval --queries FILE --olt DIR [--limit N] [--out results.jsonl]");
    const int limit = args.int_or("limit", 0);
    const std::string match = args.get_or("match", "id");
    if (match != "id" && match != "iou") throw Error("--match", "expected id or iou");

    const auto t0 = std::chrono::steady_clock::now();
    auto queries = read_queries_jsonl(*queries_path);
    if (limit > 0 && size_t(limit) < queries.size()) queries.resize(size_t(limit));
    const auto out_path = args.get("out");
    const std::set<std::string> done =
        out_path && args.flag("resume") ? finished_ids(*out_path) : std::set<std::string>{};
    std::ofstream out;
    if (out_path) {
        out.open(*out_path, args.flag("resume") ? std::ios::app : std::ios::trunc);
        if (!out) throw Error(*out_path, "cannot write");
    }

    ScoringParams params;
    if (const auto file = args.get("agent-options")) params = ScoringParams::from_json(read_json_file(*file));
    OfflineAgent agent(params);
    // The same engine as `ground` and the inspector; boxes-only OLT scenes skip rendering unless asked.
    GroundingOptions options = grounding_options(args);
    options.render = args.flag("render");
    std::unique_ptr<Renderer> renderer;
    if (options.render) renderer = make_renderer();
    AccuracyTable table(match == "id" ? Nr3dMatch::ById : Nr3dMatch::ByIou);
    std::map<std::string, Scene> scenes;
    size_t skipped = 0;
    for (const auto& q : queries) {
        if (done.count(q.text.id)) {
            ++skipped;
            continue;
        }
        auto it = scenes.find(q.text.scene_id);
        if (it == scenes.end())
            it = scenes.emplace(q.text.scene_id, load_olt_scene(*olt_dir, q.text.scene_id)).first;
        const auto q0 = std::chrono::steady_clock::now();
        const GroundingTrace trace = ground(it->second, q.text, agent, options, renderer.get());
        Prediction p = score_prediction(q.text, q.truth, trace.predicted_id, trace.predicted_box);
        p.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - q0).count();
        table.add(q.truth, p);
        if (out) out << record(q, trace, p).dump() << '\n' << std::flush;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s", table.format().c_str());
    std::printf("%zu queries, %zu scenes, %.2f s%s\n", queries.size() - skipped, scenes.size(), secs,
                skipped ? (" (" + std::to_string(skipped) + " already in the results file)").c_str() : "");
    return 0;
}

} // namespace sg::app
