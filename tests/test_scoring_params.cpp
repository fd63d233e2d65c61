// The offline agent's parameters (--agent-options FILE): every field and every relation kind's weight
// is read back under the key it is written with, and a bad file is refused naming the field.
#include "agent/scoring_params.h"
#include "cli_runner.h"
#include "error_of.h"
#include "eval_cli_fixture.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::error_of;

TEST_CASE("scoring params: every field and weight survives its JSON, keyed by its name", "[agent]") {
    ScoringParams changed;
    float next = 10.0f; // distinct from every default (all below 3)
#define SG_SCORING_FIELD(name, value) changed.name = next++;
    SG_SCORING_FIELDS(SG_SCORING_FIELD)
#undef SG_SCORING_FIELD
    for (auto& [kind, weight] : changed.weights)
        weight = next++;
    REQUIRE_FALSE(changed.weights.empty());

    const nlohmann::json j = changed.to_json();
    const ScoringParams back = ScoringParams::from_json(j);
    const ScoringParams defaults;
#define SG_SCORING_FIELD(name, value)                                                                        \
    CHECK(j[#name] == changed.name);                                                                         \
    CHECK(back.name == changed.name);                                                                        \
    CHECK(defaults.name == value);
    SG_SCORING_FIELDS(SG_SCORING_FIELD)
#undef SG_SCORING_FIELD
    for (const auto& [kind, weight] : changed.weights) {
        INFO(to_string(kind));
        CHECK(back.weight(kind) == weight);
        CHECK(j["weights"][to_string(kind)] == weight);
    }
    // A subset overrides only what it names.
    const ScoringParams one = ScoringParams::from_json({{"near_tau", 2.5}});
    CHECK(one.near_tau == 2.5f);
    CHECK(one.far_tau == defaults.far_tau);
    CHECK(one.weights == defaults.weights);
}

TEST_CASE("scoring params: an unknown field, a kind or a value that is not a number is named", "[agent]") {
    CHECK(error_of([] { (void)ScoringParams::from_json(nlohmann::json::array()); }) ==
          "agent options: expected a JSON object");
    CHECK(error_of([] {
              (void)ScoringParams::from_json({{"near_tua", 1}});
          }) == "agent options.near_tua: unknown field");
    CHECK(error_of([] {
              (void)ScoringParams::from_json({{"near_tau", "far"}});
          }) == "agent options.near_tau: expected a number");
    CHECK(error_of([] {
              (void)ScoringParams::from_json({{"weights", 1}});
          }) == "agent options.weights: expected an object");
    CHECK(error_of([] {
              (void)ScoringParams::from_json({{"weights", {{"nearish", 1}}}});
          }) == "agent options.weights.nearish: unknown kind or not a number");
}

TEST_CASE("eval --agent-options: config.json records the file as given, a bad field stops the run",
          "[agent][cli][eval]") {
    sg::test::TempDir dir("agent-options-cli");
    const auto set = sgtest::eval_cli::shipped_queries(dir.path(), 2);
    const std::string common = "eval --queries " + sgtest::eval_cli::quoted(set.queries) + " --olt " +
                               sgtest::eval_cli::quoted(set.olt) + " --agent-options ";
    const nlohmann::json overrides = {{"near_tau", 0.5}, {"weights", {{"near", 1.5}}}};
    std::ofstream(dir.path() / "good.json") << overrides.dump();
    const auto good = test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "good.json") + " --out " +
                                    sgtest::eval_cli::quoted(dir.path() / "run"));
    REQUIRE(good.exit_code == 0);
    CHECK(read_json_file(dir.path() / "run" / "config.json")["agent_options"] == overrides);

    std::ofstream(dir.path() / "bad.json") << R"({"near_tua": 0.5})";
    const auto bad = test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "bad.json") + " --out " +
                                   sgtest::eval_cli::quoted(dir.path() / "bad"));
    CHECK(bad.exit_code != 0);
    CHECK_THAT(bad.output, Contains("agent options.near_tua: unknown field"));
    CHECK_FALSE(std::filesystem::exists(dir.path() / "bad" / "config.json"));
}
