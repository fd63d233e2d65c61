// ScanNet scans as found in the field, through the real executable: what `info` and `ground` say about an
// unaligned scan, --require-alignment, and the exit code of a run that ends without an answer.
#include "cli_runner.h"
#include "scan_folder_builder.h"

#include <catch2/catch.hpp>

using namespace sg;
using Catch::Contains;

TEST_CASE("info and ground warn about a scan without axisAlignment, --require-alignment refuses it",
          "[cli][scannet]") {
    test::TempDir dir("cli_scan_v1");
    const std::string scan = test::write_tiny_scan(dir, "sceneType = Bedroom\n").string();

    auto r = test::run_cli("info " + scan);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Contains("objects: 2") && Contains("warning: ") && Contains("no axisAlignment"));
    r = test::run_cli("info --json " + scan);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Contains("\"warnings\"") && Contains("unaligned frame"));
    r = test::run_cli("info --require-alignment " + scan);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Contains("error") && Contains("no axisAlignment") && Contains("required"));

    const std::string out = (dir / "ground").string();
    r = test::run_cli("ground " + scan + " \"the table\" --no-render --out " + out);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Contains("warning: ") && Contains("no axisAlignment") && Contains("answer: id 7"));
    r = test::run_cli("ground " + scan + " \"the table\" --no-render --require-alignment --out " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Contains("no axisAlignment"));
}

TEST_CASE("ground exits non-zero when there is no answer, after writing the trace", "[cli][scannet]") {
    test::TempDir dir("cli_scan_noanswer");
    // Every annotated object lies on segments the mesh lost: the scan loads (it has geometry) but there is
    // nothing to choose from.
    const std::string scan =
        test::write_tiny_scan(dir, test::kIdentityAlignment, "scene0999_00.aggregation.json",
                              R"({"segGroups": [{"objectId": 9, "label": "ghost", "segments": [99]}]})")
            .string();
    const auto out = dir / "ground";
    const auto r = test::run_cli("ground " + scan + " \"the table\" --no-render --out " + out.string());
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Contains("no answer") && Contains("no objects"));
    CHECK(std::filesystem::exists(out / "result.json"));
}
