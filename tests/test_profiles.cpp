// --profile project|release|paper: the declared choices, the release's texts read from a clone (here an
// invented stand-in), the release's marker rule, image size, request parameters and answer rule.
#include "agent/vlm_agent.h"
#include "cli_runner.h"
#include "error_of.h"
#include "eval_cli_fixture.h"
#include "pipeline/profile.h"
#include "prompt/box_top_markers.h"
#include "release_clone_fixture.h"
#include "render/renderer.h"
#include "scene_builders.h"
#include "scripted_agent.h"
#include "util/json_file.h"
#include "vlm/python_source.h"
#include "vlm/release_answer.h"
#include "vlm_agent_fixture.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sg;
using Catch::Matchers::Contains;
using sgtest::error_of;
using sgtest::TempDir;

namespace {

std::shared_ptr<const ReleaseTexts> fake_texts(const TempDir& dir) {
    sgtest::write_fake_release(dir.path());
    return std::make_shared<const ReleaseTexts>(load_release_texts(dir.path()));
}

GroundingOptions options_of(const char* profile, const std::shared_ptr<const ReleaseTexts>& texts = nullptr) {
    GroundingOptions o;
    apply_profile(find_profile(profile), texts, o);
    return o;
}

// A chair straight under a shelf: seen from above, the shelf hides it.
Scene shelf_over_chair() {
    Scene s = test::room_scene();
    s.objects.push_back(test::box_object(5, "chair", {0, 0, 0.2f}, {0.3f, 0.3f, 0.4f}));
    s.objects.push_back(test::box_object(6, "shelf", {0, 0, 1.7f}, {1.0f, 1.0f, 0.4f}));
    s.objects.push_back(test::box_object(7, "wall", {0, 2.9f, 1.2f}, {5.0f, 0.1f, 2.4f}));
    return s;
}

GroundingTrace ground_chair(const GroundingOptions& base) {
    GroundingOptions o = base;
    o.view = ViewStrategy::BirdsEye; // the same camera for every profile
    test::ScriptedAgent agent;
    agent.parse_answer.target = "chair";
    agent.choose_answer = 5;
    const Scene scene = shelf_over_chair();
    auto renderer = make_renderer();
    return ground(scene, {"q", scene.name, "the chair under the shelf"}, agent, o, renderer.get());
}
} // namespace

TEST_CASE("profiles: three declared sets, found by name, an unknown one named with the known", "[profile]") {
    CHECK(std::string(find_profile("project").name) == "project");
    CHECK(find_profile("release").image_side == 680);
    CHECK(find_profile("paper").image_side == 1000);
    CHECK_THAT(error_of([] { find_profile("relase"); }),
               Contains("relase") && Contains("project, release, paper"));
    // The default options are the project profile's: today's behaviour is unchanged.
    const GroundingOptions defaults, project = options_of("project");
    CHECK(project.view_options.width == defaults.view_options.width);
    CHECK(project.view_options.placement == defaults.view_options.placement);
    CHECK(project.markers == defaults.markers);
    CHECK(project.fam == defaults.fam);
    CHECK(project.render_options.ceiling_cut == defaults.render_options.ceiling_cut);
    CHECK(project.render_options.ceiling_cut_m == defaults.render_options.ceiling_cut_m);
    CHECK(!project.table_format);
    const VlmAgentConfig vdefaults;
    VlmAgentConfig v;
    apply_profile(find_profile("project"), nullptr, v);
    CHECK(v.chat.temperature == vdefaults.chat.temperature);
    CHECK(v.chat.max_tokens == vdefaults.chat.max_tokens);
    CHECK(v.corrective_turns == vdefaults.corrective_turns);
    CHECK(v.answer_rule == AnswerRule::MarkedIds);
}

TEST_CASE(
    "profiles: paper is 1000 px, 0.3 m ceiling cut, the paper's pose, every visible object, depth-tested",
    "[profile]") {
    const GroundingOptions o = options_of("paper");
    CHECK(o.view_options.width == 1000);
    CHECK(o.view_options.height == 1000);
    CHECK(o.render_options.ceiling_cut);
    CHECK(o.render_options.ceiling_cut_m == Approx(0.3f));
    CHECK(o.view_options.placement == Placement::Paper);
    CHECK(o.markers == Scope::All);
    CHECK(o.marker_placement == MarkerPlacement::VisiblePart);
    CHECK(o.fam);
    CHECK(o.profile == "paper");
}

TEST_CASE("profiles: release needs the clone's texts and says how to give them", "[profile]") {
    GroundingOptions o;
    CHECK_THAT(error_of([&] { apply_profile(find_profile("release"), nullptr, o); }),
               Contains("--release-dir") && Contains("SEEGROUND_RELEASE_DIR"));
    VlmAgentConfig c;
    CHECK_THAT(error_of([&] { apply_profile(find_profile("release"), nullptr, c); }),
               Contains("--release-dir"));
}

TEST_CASE("release texts: read from the clone's files byte for byte", "[profile][release]") {
    TempDir dir("release-texts");
    const auto texts = fake_texts(dir);
    // The prompt file as it is, trailing newline included; the f-strings with their constants.
    CHECK(texts->parse->fill("system", {{"query", "x"}}) == sgtest::kFakeParsePrompt);
    CHECK(texts->parse->fill("user", {{"query", "the lamp"}}) == "Q => the lamp");
    CHECK(texts->choose->fill("system", {}) == "You pick boxes.");
    CHECK(texts->choose->fill("user", {{"spatial_text", "T"}, {"query", "the lamp"}}) ==
          "Picture above.\n\nTable:\nT\n\nZ is up, in metres.\n\nSay 'ID: <n>'\nthen why.\n\nQuery => the "
          "lamp");
    Scene s;
    s.objects.push_back(test::box_object(4, "chair", {1.0f, 2.0f, 0.5f}, {0.46f, 0.5f, 1.0f}));
    s.objects.push_back(test::box_object(8, "wall", {0, 0, 1}, {1, 1, 1}));
    s.objects.push_back(test::box_object(9, "lamp", {-0.004f, 0, 0.2505f}, {0.24f, 0.2f, 0.5f}));
    CHECK(format_table(s, texts->table) ==
          "#4 chair size 0.5 at 1.00,0.500\n#9 lamp size 0.2 at -0.00,0.250");
    CHECK(format_table(s, texts->table, {9}) == "#9 lamp size 0.2 at -0.00,0.250");
}

TEST_CASE("release texts: a missing file, function or constant is named with its file",
          "[profile][release]") {
    TempDir dir("release-missing");
    sgtest::write_fake_release(dir.path());
    SECTION("not a folder") {
        CHECK_THAT(error_of([&] { load_release_texts(dir.path() / "nope"); }),
                   Contains("nope") && Contains("not a folder"));
    }
    SECTION("the prompt file") {
        std::filesystem::remove(dir.path() / "prompts" / "parsing_query.txt");
        CHECK_THAT(error_of([&] { load_release_texts(dir.path()); }),
                   Contains("parsing_query.txt") && Contains("no such file"));
    }
    SECTION("a constant the image text uses") {
        std::string text = sgtest::kFakeInference;
        text.replace(text.find("AXES = "), 4, "AXIS");
        sgtest::write_text(dir.path() / "inference" / "inference_scanrefer.py", text);
        CHECK_NOTHROW(load_release_texts(dir.path(), "nr3d"));
        CHECK_THAT(error_of([&] { load_release_texts(dir.path(), "scanrefer"); }),
                   Contains("inference_scanrefer.py") && Contains("AXES"));
    }
    SECTION("SYSTEM_INFO") {
        std::string text = sgtest::kFakeInference;
        text.erase(text.find("SYSTEM_INFO = "), std::string("SYSTEM_INFO = \"You pick boxes.\"\n").size());
        sgtest::write_text(dir.path() / "inference" / "inference_nr3d.py", text);
        CHECK_THAT(error_of([&] { load_release_texts(dir.path()); }),
                   Contains("inference_nr3d.py") && Contains("SYSTEM_INFO"));
    }
    SECTION("the table's function") {
        sgtest::write_text(dir.path() / "inference" / "utils.py", "def other():\n    pass\n");
        CHECK_THAT(error_of([&] { load_release_texts(dir.path()); }),
                   Contains("utils.py") && Contains("generate_objects_info"));
    }
    SECTION("an unknown dataset") {
        CHECK_THAT(error_of([&] { load_release_texts(dir.path(), "sr3d"); }), Contains("sr3d"));
    }
}

TEST_CASE("python source: escapes, raw strings, adjacent literals, f-string fields", "[profile][release]") {
    const auto src =
        PythonSource::from_text("A = 'x\\ty\\\\n\\u00e9'\nB = r\"a\\nb\"\nC = \"one \" 'two'\nD = 3\n"
                                "def f(a):\n    s = f\"{{lit}} {a['k'][2]:.2f}!\"\n",
                                "mod.py");
    CHECK(src.constant("A") == "x\ty\\n\xc3\xa9");
    CHECK(src.constant("B") == "a\\nb");
    CHECK(src.constant("C") == "one two");
    CHECK_THAT(error_of([&] { (void)src.constant("D"); }), Contains("mod.py") && Contains("D"));
    CHECK_THAT(error_of([&] { (void)src.constant("E"); }), Contains("mod.py") && Contains("E"));
    const auto pieces = split_fstring(src.fstring_after("f", "s =").value, "mod.py");
    REQUIRE(pieces.size() == 3);
    CHECK(pieces[0].text == "{lit} ");
    CHECK(pieces[1].field);
    CHECK(pieces[1].text == "a['k'][2]");
    CHECK(pieces[1].spec == ".2f");
    CHECK(pieces[2].text == "!");
    CHECK_THAT(error_of([] { read_py_string("'open", 0, "m.py"); }),
               Contains("m.py") && Contains("not closed"));
}

TEST_CASE("release answer rule: read as the release's parse_response reads it", "[profile][release]") {
    CHECK(parse_predicted_id_release("Predicted ID: 12\nExplanation: by the door").id == 12);
    CHECK(parse_predicted_id_release("Predicted ID: 12\nExplanation: by the door").reason == "by the door");
    CHECK(parse_predicted_id_release("Predicted ID: 3\\nExplanation: literal backslash-n").id == 3);
    CHECK(parse_predicted_id_release("Predicted ID: 4\nPredicted ID: 1_5").id == 15); // the last line, int()
    CHECK(parse_predicted_id_release("Predicted ID: 7: really").id == 7);
    CHECK(!parse_predicted_id_release("**Predicted ID**: 3").id); // no markdown
    CHECK(!parse_predicted_id_release("  Predicted ID: 3").id);   // starts the line exactly
    CHECK(!parse_predicted_id_release("Predicted ID: 3.").id);    // int("3.") fails
    CHECK(!parse_predicted_id_release("The answer is ID 3").id);  // no fallback
    CHECK(parse_predicted_id_release("Predicted ID:  -2 ").id == -2);
}

TEST_CASE("release profile: 680 px, markers only on targets and anchors at their box's top-face centre, "
          "no depth test",
          "[profile][release]") {
    TempDir dir("release-markers");
    const auto texts = fake_texts(dir);
    const GroundingTrace project = ground_chair(options_of("project"));
    const GroundingTrace release = ground_chair(options_of("release", texts));
    // The project's depth test finds the chair under the shelf hidden and marks the shelf.
    auto ids = [](const GroundingTrace& t) {
        std::vector<int> out;
        for (const auto& m : t.markers)
            out.push_back(m.id);
        return out;
    };
    CHECK(std::find(project.hidden_ids.begin(), project.hidden_ids.end(), 5) != project.hidden_ids.end());
    CHECK(std::find(ids(project).begin(), ids(project).end(), 6) != ids(project).end());
    CHECK(project.prompted_image.width == 1000);
    // The release marks only the matched chair, hidden or not, where its top face projects.
    REQUIRE(ids(release) == std::vector<int>{5});
    CHECK(release.prompted_image.width == 680);
    CHECK(release.prompted_image.height == 680);
    const Scene scene = shelf_over_chair();
    const Box chair = scene.find(5)->box;
    glm::vec2 top(0.0f);
    for (int c = 0; c < 4; ++c) {
        const glm::vec3 corner((c & 1) ? chair.max().x : chair.min().x,
                               (c & 2) ? chair.max().y : chair.min().y, chair.max().z);
        const glm::vec3 q = release.camera.project(corner);
        top += glm::vec2(q.x, q.y) * 0.25f;
    }
    CHECK(release.markers[0].x == Approx(top.x).margin(0.01));
    CHECK(release.markers[0].y == Approx(top.y).margin(0.01));
    // The table lists every object but the labels the clone skips ("wall"), in the clone's format.
    CHECK_THAT(release.spatial_text, Contains("#5 chair") && Contains("#6 shelf") && !Contains("wall"));
}

TEST_CASE("release profile: nothing matched marks every object and a box out of view gets none",
          "[profile][release]") {
    Scene s = shelf_over_chair();
    Camera cam;
    cam.eye = {0, -2.5f, 1.5f};
    cam.target = {0, 0, 0.5f};
    cam.width = cam.height = 680;
    const auto markers = box_top_markers(s, cam, {5, 6, 100, 101});
    std::vector<int> ids;
    for (const auto& m : markers)
        ids.push_back(m.id);
    CHECK(std::find(ids.begin(), ids.end(), 5) != ids.end());
    CHECK(std::find(ids.begin(), ids.end(), 6) != ids.end());
    CHECK(std::find(ids.begin(), ids.end(), 100) == ids.end()); // behind the camera's left shoulder
    test::ScriptedAgent agent;
    agent.parse_answer.target = "spaceship";
    agent.choose_answer = 5;
    GroundingOptions o = options_of("release", [] {
        static TempDir dir("release-all");
        return fake_texts(dir);
    }());
    o.view = ViewStrategy::BirdsEye;
    auto renderer = make_renderer();
    const GroundingTrace t = ground(s, {"q", s.name, "the spaceship"}, agent, o, renderer.get());
    CHECK(t.markers.size() >= 3); // every object is a candidate, and each in view gets its marker
}

TEST_CASE("release profile: requests without temperature or max_tokens, the clone's texts, any id taken",
          "[profile][release][vlm]") {
    TempDir dir("release-agent");
    const auto texts = fake_texts(dir);
    sgtest::TestServer server([](const httplib::Request& req, httplib::Response& res, int) {
        const bool choose = req.body.find("image_url") != std::string::npos;
        res.set_content(sgtest::completion(choose ? "Predicted ID: 999\nExplanation: far away"
                                                  : "{\"Target\": \"chair\", \"Anchor\": [\"window\"]}"),
                        "application/json");
    });
    VlmAgentConfig c = sgtest::agent_config(server);
    apply_profile(find_profile("release"), texts, c);
    VlmAgent agent(c);
    std::vector<Exchange> log;
    const ParsedQuery parsed = agent.parse({"q1", "s", "the chair by the window"}, {"chair", "window"}, log);
    CHECK(parsed.target == "chair");
    sgtest::ChoiceFixture f;
    const Choice choice = agent.choose(f.context(), log);
    CHECK(choice.id == 999); // not marked, not in the scene: the release takes it all the same
    CHECK(choice.reason == "far away");
    const auto received = server.received();
    REQUIRE(received.size() == 2); // no corrective turn
    const auto parse = received[0].json(), choose = received[1].json();
    for (const auto& body : {parse, choose}) {
        CHECK(!body.contains("temperature"));
        CHECK(!body.contains("max_tokens"));
    }
    CHECK(parse["messages"][0]["content"] == sgtest::kFakeParsePrompt);
    CHECK(parse["messages"][1]["content"] ==
          nlohmann::json::array({{{"type", "text"}, {"text", "Q => the chair by the window"}}}));
    CHECK(choose["messages"][0]["content"] == "You pick boxes.");
    const auto& parts = choose["messages"][1]["content"];
    REQUIRE(parts.size() == 2);
    CHECK(parts[0]["type"] == "image_url"); // the image first, the text (ending with the query) last
    const std::string text = parts[1]["text"];
    CHECK(text.rfind("Picture above.\n\nTable:\n", 0) == 0);
    CHECK(text.size() > f.query.utterance.size());
    CHECK(text.substr(text.size() - f.query.utterance.size()) == f.query.utterance);

    // The project profile sends its sampling parameters and keeps to marked ids.
    VlmAgentConfig p = sgtest::agent_config(server);
    apply_profile(find_profile("project"), nullptr, p);
    VlmAgent project(p);
    CHECK(!project.choose(f.context(), log).id);
    const auto body = server.received()[2].json();
    CHECK(body["temperature"] == 0.0);
    CHECK(body["max_tokens"] == 512);
}

TEST_CASE("profiles on the command line: options override, config.json and summary.md name the profile",
          "[profile][cli]") {
    TempDir dir("profile-cli");
    const auto set = sgtest::eval_cli::shipped_queries(dir.path(), 2);
    const std::string common = "eval --queries " + sgtest::eval_cli::quoted(set.queries) + " --olt " +
                               sgtest::eval_cli::quoted(set.olt) + " --render --out ";
    const auto paper = test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "paper") +
                                     " --profile paper --size 800");
    REQUIRE(paper.exit_code == 0);
    const auto config = read_json_file(dir.path() / "paper" / "config.json");
    CHECK(config["profile"] == "paper");
    CHECK(config["options"]["profile"] == "paper");
    CHECK(config["options"]["placement"] == "paper");
    CHECK(config["options"]["size"] == nlohmann::json::array({800, 800})); // --size overrides 1000
    std::ifstream md(dir.path() / "paper" / "summary.md");
    const std::string summary((std::istreambuf_iterator<char>(md)), {});
    CHECK_THAT(summary, Contains("Profile: `paper`"));

    const auto no_dir = test::run_cli_env(
        "SEEGROUND_RELEASE_DIR=", common + sgtest::eval_cli::quoted(dir.path() / "r") + " --profile release");
    CHECK(no_dir.exit_code != 0);
    CHECK_THAT(no_dir.output, Contains("--release-dir"));
    const auto bad_dir =
        test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "r") +
                      " --profile release --release-dir " + sgtest::eval_cli::quoted(dir.path() / "missing"));
    CHECK(bad_dir.exit_code != 0);
    CHECK_THAT(bad_dir.output, Contains("missing"));
    const auto stray =
        test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "s") + " --release-dir /tmp");
    CHECK(stray.exit_code != 0);
    CHECK_THAT(stray.output, Contains("--profile release"));

    sgtest::write_fake_release(dir.path() / "clone");
    const auto release =
        test::run_cli(common + sgtest::eval_cli::quoted(dir.path() / "rel") +
                      " --profile release --release-dir " + sgtest::eval_cli::quoted(dir.path() / "clone"));
    REQUIRE(release.exit_code == 0);
    const auto rconfig = read_json_file(dir.path() / "rel" / "config.json");
    CHECK(rconfig["profile"] == "release");
    CHECK(rconfig["options"]["size"] == nlohmann::json::array({680, 680}));
    CHECK(rconfig["options"]["marker_placement"] == "box-top");
    CHECK(rconfig["options"]["ceiling_cut"] == false);
}

TEST_CASE("release profile: an answer the server cut off is read like any other", "[profile][release][vlm]") {
    TempDir dir("release-length");
    const auto texts = fake_texts(dir);
    sgtest::TestServer server([](const httplib::Request&, httplib::Response& res, int) {
        auto body = nlohmann::json::parse(sgtest::completion("Predicted ID: 7\nExplanation: the one by"));
        body["choices"][0]["finish_reason"] = "length";
        res.set_content(body.dump(), "application/json");
    });
    VlmAgentConfig c = sgtest::agent_config(server);
    apply_profile(find_profile("release"), texts, c);
    VlmAgent agent(c);
    std::vector<Exchange> log;
    sgtest::ChoiceFixture f;
    const Choice choice = agent.choose(f.context(), log);
    CHECK(choice.id == 7);
    CHECK(log.back().meta["truncated"] == true);
    CHECK(server.received().size() == 1); // no retry with a larger budget: the release sends none
}
