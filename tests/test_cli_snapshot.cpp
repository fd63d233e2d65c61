// `--reference` as a CI job uses it (issue 33, item 4): the output never overwrites the reference, a missing
// reference fails instead of writing itself, the exit codes 0 / 1 / 2 tell match, mismatch and error apart,
// stale .actual/.diff images do not outlive a match, and --junit reports the check. Every run states CI
// itself, so the suite behaves the same when ctest runs under CI=true.
#include "cli_runner.h"
#include "scene/io.h"
#include "scene/procedural.h"
#include "scene_test_files.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace sg;
namespace fs = std::filesystem;

namespace {
const char* kNoCi = "CI=";
const char* kInCi = "CI=true";

fs::path write_room(const test::TempDir& dir) {
    write_scene_folder(dir / "room", make_procedural_room());
    return dir / "room";
}

std::string render_cmd(const fs::path& scene, const std::string& view, const fs::path& out) {
    return "render " + scene.string() + " --size 120 --view " + view + " -o " + out.string();
}

std::string bytes_of(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// A reference made the way a developer makes one: --update-reference, outside CI.
fs::path make_reference(const fs::path& scene, const test::TempDir& dir) {
    const fs::path ref = dir / "golden.png";
    const auto r = test::run_cli_env(kNoCi, render_cmd(scene, "bev", dir / "made.png") + " --reference " +
                                                ref.string() + " --update-reference");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(fs::exists(ref));
    return ref;
}
} // namespace

TEST_CASE("snapshot: an output that is the reference is an error (exit 2), never an overwrite",
          "[cli][snapshot][ci]") {
    test::TempDir dir("snap_same");
    const auto scene = write_room(dir);
    const fs::path ref = make_reference(scene, dir);
    const std::string before = bytes_of(ref);
    // Another view would overwrite the golden with a different image and then "match" it.
    for (const std::string& out : {ref.string(), (dir.path() / "." / "golden.png").string()}) {
        const auto r = test::run_cli_env(kNoCi, render_cmd(scene, "corner2center", out) + " --reference " +
                                                    ref.string() + " --update-reference");
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.output, Catch::Contains("is the output itself"));
    }
    fs::create_symlink(ref, dir / "link.png"); // the same file under another name
    auto r = test::run_cli_env(kNoCi, render_cmd(scene, "corner2center", dir / "link.png") + " --reference " +
                                          ref.string());
    CHECK(r.exit_code == 2);
    CHECK(bytes_of(ref) == before);

    // ground --out D --reference D/prompted.png and figure -o f.png --reference f.png, as in the issue.
    fs::create_directories(dir / "g");
    fs::copy_file(ref, dir / "g" / "prompted.png");
    r = test::run_cli_env(kNoCi, "ground " + scene.string() + " 'the chair' --size 120 --out " +
                                     (dir / "g").string() + " --reference " +
                                     (dir / "g" / "prompted.png").string());
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(bytes_of(dir / "g" / "prompted.png") == before);
    CHECK_FALSE(fs::exists(dir / "g" / "result.json")); // refused before any work
    r = test::run_cli_env(kNoCi, "figure " + scene.string() + " 'the chair' --width 200px -o " +
                                     ref.string() + " --reference " + ref.string());
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(bytes_of(ref) == before);
}

TEST_CASE("snapshot: a missing reference fails (exit 2) and is written only with --update-reference",
          "[cli][snapshot][ci]") {
    test::TempDir dir("snap_missing");
    const auto scene = write_room(dir);
    const fs::path ref = dir / "never_committed.png";
    const std::string check = render_cmd(scene, "bev", dir / "out.png") + " --reference " + ref.string();

    auto r = test::run_cli_env(kInCi, check);
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("does not exist") && Catch::Contains("CI is set"));
    r = test::run_cli_env(kNoCi, check + " --require-reference");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("--require-reference"));
    r = test::run_cli_env(kNoCi, check); // outside CI too: a typo in the path must not pass
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("pass --update-reference"));
    // CI never writes one, even when a job's script says --update-reference.
    r = test::run_cli_env(kInCi, check + " --update-reference");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("CI"));
    r = test::run_cli_env(kNoCi, check + " --update-reference --require-reference");
    CHECK(r.exit_code == 2);
    CHECK_FALSE(fs::exists(ref));

    // A missing folder is a typo, not something to create.
    r = test::run_cli_env(kNoCi, render_cmd(scene, "bev", dir / "out.png") + " --reference " +
                                     (dir / "no_such_dir" / "g.png").string() + " --update-reference");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("does not exist"));
    CHECK_FALSE(fs::exists(dir / "no_such_dir"));

    r = test::run_cli_env(kNoCi, check + " --update-reference");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("wrote " + ref.string()));
    CHECK(fs::exists(ref));
    r = test::run_cli_env(kInCi, check); // and CI then checks against it
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("matches"));
}

TEST_CASE("snapshot: exit 0 match, 1 mismatch, 2 error, as --help says", "[cli][snapshot][ci]") {
    test::TempDir dir("snap_codes");
    const auto scene = write_room(dir);
    const fs::path ref = make_reference(scene, dir);
    const std::string with_ref = " --reference " + ref.string();
    auto r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "a.png") + with_ref);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    r = test::run_cli_env(kInCi, render_cmd(scene, "corner2center", dir / "b.png") + with_ref);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Catch::Contains("differs from"));
    // Tool errors, before or after the render: a broken check is not a failed one.
    r = test::run_cli_env(kInCi, render_cmd(dir / "no_scene", "bev", dir / "c.png") + with_ref);
    CHECK(r.exit_code == 2);
    r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "c.png") + with_ref + " --threshold 2");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("--threshold"));
    r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "c.png") + " --reference=" + ref.string() +
                                     " --sise 3");
    CHECK(r.exit_code == 2);
    r = test::run_cli_env(kInCi, "ground " + scene.string() + " 'the chair' --no-render --out " +
                                     (dir / "g").string() + with_ref); // no image: nothing was checked
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("no image to compare"));
    r = test::run_cli_env(kInCi, render_cmd(dir / "no_scene", "bev", dir / "c.png")); // no check: as before
    CHECK(r.exit_code == 1);

    for (const char* command : {"render", "ground", "compare", "figure"}) {
        r = test::run_cli(std::string(command) + " --help");
        INFO(command);
        CHECK(r.exit_code == 0);
        CHECK_THAT(r.output, Catch::Contains("exit 0 match, 1 mismatch, 2 error") &&
                                 Catch::Contains("<name>.actual.png") && Catch::Contains("<name>.diff.png") &&
                                 Catch::Contains("--update-reference") && Catch::Contains("--junit"));
    }
}

TEST_CASE("snapshot: a match removes the stale .actual.png and .diff.png of an earlier failure",
          "[cli][snapshot][ci]") {
    test::TempDir dir("snap_stale");
    const auto scene = write_room(dir);
    const fs::path ref = make_reference(scene, dir);
    const std::string with_ref = " --reference " + ref.string();
    auto r = test::run_cli_env(kInCi, render_cmd(scene, "corner2center", dir / "out.png") + with_ref);
    INFO(r.output);
    REQUIRE(r.exit_code == 1);
    REQUIRE(fs::exists(dir / "golden.actual.png"));
    REQUIRE(fs::exists(dir / "golden.diff.png"));
    // Leftovers from a run that wrote its output elsewhere: also beside the output folder of this one.
    fs::create_directories(dir / "o");
    fs::copy_file(dir / "golden.diff.png", dir / "o" / "golden.diff.png");

    r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "o" / "out.png") + with_ref);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("removed stale"));
    CHECK_FALSE(fs::exists(dir / "golden.actual.png"));
    CHECK_FALSE(fs::exists(dir / "golden.diff.png"));
    CHECK_FALSE(fs::exists(dir / "o" / "golden.diff.png"));
    CHECK(fs::exists(ref));
}

TEST_CASE("snapshot --junit: one testcase per check, a failure with the share of pixels off",
          "[cli][snapshot][ci]") {
    test::TempDir dir("snap_junit");
    const auto scene = write_room(dir);
    const fs::path ref = make_reference(scene, dir);
    const fs::path xml = dir / "report.xml";
    const std::string with_ref = " --reference " + ref.string() + " --junit " + xml.string();

    auto r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "a.png") + with_ref);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    std::string report = bytes_of(xml);
    CHECK_THAT(report, Catch::Contains("<testcase") && Catch::Contains(ref.string()) &&
                           Catch::Contains("failures=\"0\" errors=\"0\"") && !Catch::Contains("<failure"));

    r = test::run_cli_env(kInCi, render_cmd(scene, "corner2center", dir / "b.png") + with_ref);
    CHECK(r.exit_code == 1);
    report = bytes_of(xml);
    CHECK_THAT(report, Catch::Contains("failures=\"1\"") && Catch::Contains("<failure message=\"") &&
                           Catch::Contains("% of pixels differ"));

    r = test::run_cli_env(kInCi, render_cmd(scene, "bev", dir / "c.png") + " --reference " +
                                     (dir / "missing.png").string() + " --junit " + xml.string());
    CHECK(r.exit_code == 2);
    report = bytes_of(xml);
    CHECK_THAT(report, Catch::Contains("errors=\"1\"") && Catch::Contains("<error message=\"") &&
                           Catch::Contains("does not exist"));
}
