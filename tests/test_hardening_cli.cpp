// Property: no number given to `ground`, `compare` or `render`, on the command line or in a scene file,
// crashes the program. NaN, +-infinity and 1e38 in every numeric option and every box field give a clear
// error naming the option or field and exit 1; 0 either works or gives such an error. At 1819a42 a NaN
// camera made int(NaN) pixel indices and most of these exited 139.
#include "cli_runner.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace sg;

namespace {
const char* kGoodOlt =
    R"([{"bbox_id":0,"target":"bed","bbox_3d":[1,1,0.5,2,2,1]},{"bbox_id":1,"target":"lamp","bbox_3d":[3,1,0.5,1,1,1]}])";

struct Value {
    const char* cli;  // as typed after --option=
    const char* json; // as written in a JSON file (which has no NaN or infinity literal)
    bool zero;
};
const Value kValues[] = {{"nan", "NaN", false},
                         {"inf", "1e999", false},
                         {"-inf", "-1e999", false},
                         {"1e38", "1e38", false},
                         {"0", "0", true}};

std::string command_line(const std::string& command, const std::string& scene, const test::TempDir& dir) {
    if (command == "render") return "render " + scene + " -o " + (dir / "r.png").string() + " --size 48";
    return command + " " + scene + " 'the bed' --out " + (dir / command).string() + " --size 48";
}

// The outcome every bad number must have: exit 1 (not a signal, not an uncaught exception) and a message
// that names what was wrong. With --reference an error is exit 2 (1 is a mismatch).
void check_refused(const test::CliResult& r, const std::string& names, int error_code = 1) {
    CHECK(r.exit_code == error_code);
    CHECK_THAT(r.output, Catch::Contains(names));
    CHECK_THAT(r.output, !Catch::Contains("unexpected error"));
}

void check_zero(const test::CliResult& r, const std::string& names, int error_code = 1) {
    CHECK((r.exit_code == 0 || r.exit_code == error_code));
    if (r.exit_code == error_code) CHECK_THAT(r.output, Catch::Contains(names));
    CHECK_THAT(r.output, !Catch::Contains("unexpected error"));
}
} // namespace

TEST_CASE("the issue's overflowing box: an error naming the field, not a segfault",
          "[hardening][cli][camera]") {
    test::TempDir dir("hard_overflow");
    test::write_file(dir / "s.json", R"([{"bbox_id":0,"target":"bed","bbox_3d":[1,1,0.5,2,2,1]},)"
                                     R"({"bbox_id":1,"target":"lamp","bbox_3d":[3e38,0,0,1e38,1,1]}])");
    const auto r = test::run_cli("ground " + (dir / "s.json").string() + " 'the bed' --out " +
                                 (dir / "o").string() + " --size 48");
    INFO(r.output);
    check_refused(
        r, "s.json[1].bbox_3d[0] (centre): expected a number from -1000000 to 1000000 metres, got 3e+38");
}

TEST_CASE("every numeric option of ground, compare and render refuses NaN, infinities and 1e38",
          "[hardening][cli][camera][slow]") {
    test::TempDir dir("hard_options");
    const auto scene = dir / "s.json";
    test::write_file(scene, kGoodOlt);
    const std::vector<std::string> view = {"fov",         "point-px", "point-radius",
                                           "ceiling-cut", "size",     "threshold"};
    const std::vector<std::string> grounding = {
        "back", "rise", "eye-height", "corner", "depth-tolerance", "min-visible-px"};
    struct Command {
        std::string name;
        std::vector<std::string> options;
    };
    std::vector<Command> commands = {{"ground", view}, {"compare", view}, {"render", view}};
    for (auto& c : commands)
        if (c.name != "render") c.options.insert(c.options.end(), grounding.begin(), grounding.end());
    commands[1].options.push_back("target");
    commands[2].options.push_back("corner");
    for (const char* vec : {"eye", "at", "background"})
        commands[2].options.push_back(vec);
    int references = 0;
    for (const auto& c : commands)
        for (const auto& option : c.options)
            for (const Value& v : kValues) {
                std::string value = v.cli;
                std::string extra;
                if (option == "eye") value += ",0,1", extra = " --at=3,1,0.5";
                if (option == "at") value += ",1,0.5", extra = " --eye=0,-3,1.5";
                if (option == "background") value = "255," + value + ",255";
                // A fresh reference each time, written by --update-reference (outside CI, whatever the
                // suite runs under), so only the threshold decides.
                const bool snapshot = option == "threshold";
                if (snapshot)
                    extra = " --update-reference --reference=" +
                            (dir / ("ref_" + c.name + "_" + std::to_string(++references) + ".png")).string();
                const std::string args =
                    command_line(c.name, scene.string(), dir) + " '--" + option + "=" + value + "'" + extra;
                const auto r = test::run_cli_env(snapshot ? "CI=" : "", args);
                INFO(args << "\n" << r.output);
                const int error_code = snapshot ? 2 : 1;
                v.zero ? check_zero(r, "--" + option, error_code)
                       : check_refused(r, "--" + option, error_code);
            }
}

TEST_CASE("every box field of the scene refuses NaN, infinities and 1e38 in all three commands",
          "[hardening][cli][camera][slow]") {
    test::TempDir dir("hard_boxes");
    for (int field = 0; field < 6; ++field)
        for (const Value& v : kValues) {
            std::string box = "[3,1,0.5,1,1,1]";
            std::vector<std::string> parts = {"3", "1", "0.5", "1", "1", "1"};
            parts[size_t(field)] = v.json;
            box = "[" + parts[0];
            for (size_t i = 1; i < 6; ++i)
                box += "," + parts[i];
            box += "]";
            const auto scene = dir / "s.json";
            test::write_file(scene, R"([{"bbox_id":0,"target":"bed","bbox_3d":[1,1,0.5,2,2,1]},)"
                                    R"({"bbox_id":1,"target":"lamp","bbox_3d":)" +
                                        box + "}]");
            for (const char* command : {"ground", "compare", "render"}) {
                const auto r = test::run_cli(command_line(command, scene.string(), dir));
                INFO(command << " with bbox_3d " << box << "\n" << r.output);
                // NaN and 1e999 are not JSON numbers: the parser's error names the file.
                v.zero ? check_zero(r, "s.json") : check_refused(r, "s.json");
                if (std::string(v.json) == "1e38")
                    CHECK_THAT(r.output, Catch::Contains("bbox_3d[" + std::to_string(field) + "]"));
            }
        }
}

TEST_CASE("PLY coordinates: NaN, infinities and 1e38 name the vertex in all three commands",
          "[hardening][cli][camera][ply]") {
    test::TempDir dir("hard_ply");
    for (int axis = 0; axis < 3; ++axis)
        for (const Value& v : kValues) {
            std::vector<std::string> xyz = {"1", "2", "0.5"};
            xyz[size_t(axis)] = v.cli;
            const auto scene = dir / "s.ply";
            test::write_file(scene,
                             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nproperty int instance\nend_header\n0 0 0 0\n1 1 1 0\n" +
                                 xyz[0] + " " + xyz[1] + " " + xyz[2] + " 1\n");
            for (const char* command : {"ground", "compare", "render"}) {
                const auto r = test::run_cli(command_line(command, scene.string(), dir));
                INFO(command << " with vertex " << xyz[0] << " " << xyz[1] << " " << xyz[2] << "\n"
                             << r.output);
                v.zero ? check_zero(r, "vertex 2") : check_refused(r, "vertex 2");
            }
        }
}

TEST_CASE("render accepts a field of view of 1 and of 179 degrees, as the message says", "[hardening][cli]") {
    test::TempDir dir("hard_fov");
    test::write_file(dir / "s.json", kGoodOlt);
    for (const char* fov : {"1", "179"}) {
        const auto r = test::run_cli("render " + (dir / "s.json").string() + " -o " +
                                     (dir / "r.png").string() + " --size 48 --fov " + fov);
        INFO(r.output);
        CHECK(r.exit_code == 0);
    }
    const auto r = test::run_cli("render " + (dir / "s.json").string() + " -o " + (dir / "r.png").string() +
                                 " --size 48 --fov 0.5");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Catch::Contains("--fov: expected a number from 1 to 179 degrees, got 0.5"));
}

TEST_CASE("whole-number options beyond 32 bits are errors, not undefined casts", "[hardening][cli]") {
    test::TempDir dir("hard_ints");
    test::write_file(dir / "s.json", kGoodOlt);
    test::write_file(dir / "q.jsonl", R"({"id":"a","scene_id":"s","utterance":"the bed","target_id":0})"
                                      "\n");
    for (const char* option : {"--jobs=1e20", "--limit=-1e300", "--workers=nan", "--min-visible-px=2.5"}) {
        const auto r = test::run_cli("eval --queries " + (dir / "q.jsonl").string() + " --olt " +
                                     dir.path().string() + " " + option);
        INFO(option << "\n" << r.output);
        CHECK(r.exit_code == 1);
        const std::string name = std::string(option).substr(0, std::string(option).find('='));
        CHECK_THAT(r.output, Catch::Contains(name + ": expected a"));
    }
}

TEST_CASE("a static view of one zero-sized box from eye height 0 keeps a direction",
          "[hardening][cli][camera]") {
    // Every value legal, yet the eye landed on the box it looked at: NaN camera, exit 139 at 1819a42.
    test::TempDir dir("hard_zero_view");
    test::write_file(dir / "s.json", R"([{"bbox_id":0,"target":"lamp","bbox_3d":[0,0,0,0,0,0]}])");
    for (const char* view : {"center2corner", "edge2center", "corner2center", "bev"}) {
        const auto r =
            test::run_cli("ground " + (dir / "s.json").string() + " 'the lamp' --out " +
                          (dir / "o").string() + " --size 48 --eye-height 0 --rise 0 --view " + view);
        INFO(view << "\n" << r.output);
        CHECK(r.exit_code == 0);
        CHECK_THAT(r.output, Catch::Contains("answer: id 0 (lamp)"));
    }
}
