// Per-query overhead with the scene in memory and the VLM left out (issue [perf]: <= 30 ms at 200k
// points): sg::ground() with an agent that answers at once, so what is timed is the engine's work
// (label matching, view, render, visibility, markers, spatial text) plus the PNG encode of the
// prompted image that a VLM agent does before sending it. The stages are reported as counters.
#include "bench_common.h"

#include "pipeline/pipeline.h"
#include "image/image.h"
#include "render/renderer.h"

#include <chrono>

namespace sg::bench {
namespace {

// Answers at once: the target is a label of the scene, the choice the first marked object. Its
// choose() encodes the prompted image as PNG, as the VLM agent does.
class InstantAgent : public Agent {
  public:
    size_t png_bytes = 0;
    [[nodiscard]] std::string name() const override { return "instant"; }
    ParsedQuery parse(const QueryText&, const std::vector<std::string>&, std::vector<Exchange>&) override {
        return {"chair", {"table"}, nlohmann::json::object()};
    }
    Choice choose(const ChoiceContext& c, std::vector<Exchange>&) override {
        if (c.image) png_bytes = encode_png(*c.image).size();
        if (c.marked_ids.empty()) return {std::nullopt, "nothing marked"};
        return {c.marked_ids.front(), "first marked"};
    }
};

void BM_Query(benchmark::State& state, size_t n, Placement placement, int views) {
    const Scene& scene = room_with_points(n);
    auto renderer = make_renderer();
    InstantAgent agent;
    const QueryText q{"bench_q0", scene.name, "the chair next to the table"};
    GroundingOptions options;
    options.view_options.placement = placement;
    options.views = views;
    ground(scene, q, agent, options, renderer.get()); // upload once, as an evaluation over one scene does
    StageTimes sum;
    for (auto _ : state) {
        const GroundingTrace t = ground(scene, q, agent, options, renderer.get());
        if (!t.predicted_id) state.SkipWithError(("no prediction: " + t.error).c_str());
        sum.parse_ms += t.times.parse_ms + t.times.match_ms;
        sum.view_ms += t.times.view_ms;
        sum.render_ms += t.times.render_ms;
        sum.visibility_ms += t.times.visibility_ms;
        sum.markers_ms += t.times.markers_ms;
        sum.text_ms += t.times.text_ms;
        sum.choose_ms += t.times.choose_ms;
    }
    const auto avg = benchmark::Counter::kAvgIterations;
    state.counters["parse_match_ms"] = {sum.parse_ms, avg};
    state.counters["view_ms"] = {sum.view_ms, avg};
    state.counters["render_ms"] = {sum.render_ms, avg};
    state.counters["visibility_ms"] = {sum.visibility_ms, avg};
    state.counters["markers_ms"] = {sum.markers_ms, avg};
    state.counters["text_ms"] = {sum.text_ms, avg};
    state.counters["png_ms"] = {sum.choose_ms, avg}; // the agent's choose() is the PNG encode
    state.counters["png_kb"] = double(agent.png_bytes) / 1024.0;
    state.counters["points"] = double(scene.points.size());
}

[[maybe_unused]] const bool registered = [] {
    // The default (framed) placement: its view_ms is the view search's probe renders; this query's paper
    // pose already shows everything, so the search stops after one probe, as it does for most queries.
    timed(benchmark::RegisterBenchmark("query_overhead/200000", BM_Query, size_t(200000), Placement::Framed,
                                       1));
    timed(benchmark::RegisterBenchmark("query_overhead/200000/paper", BM_Query, size_t(200000),
                                       Placement::Paper, 1));
    // Every pose probed (a second view is always searched for) and two views rendered: the worst case.
    timed(benchmark::RegisterBenchmark("query_overhead/200000/views2", BM_Query, size_t(200000),
                                       Placement::Framed, 2));
    return true;
}();

} // namespace
} // namespace sg::bench
