// Every input that made a fuzz target fail (crash, hang, sanitizer report, stray exception) is kept in
// tests/fuzz_regressions/ and fed to its reader here, by file-name prefix: ply_, olt_, queries_, answer_,
// json_ (tests/fuzz_regressions/known/ holds open findings, each with its own [!shouldfail] test). A reader
// may return a result or throw sg::Error naming the input; nothing else. To add a finding, copy libFuzzer's
// crash file there under a name that says what it was.
#include "eval/dataset_readers.h"
#include "eval/query.h"
#include "scene/io.h"
#include "util/error.h"
#include "vlm/answer_parse.h"

#include "scene_test_files.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace sg;
namespace fs = std::filesystem;

namespace {
const fs::path kDir = fs::path(SG_SOURCE_DIR) / "tests" / "fuzz_regressions";

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

bool starts_with(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

// Runs one input; returns what went wrong, or "" when the reader behaved.
std::string run(const fs::path& p) {
    const std::string name = p.filename().string();
    try {
        if (starts_with(name, "ply_")) {
            (void)read_ply(p);
        } else if (starts_with(name, "olt_")) {
            (void)read_olt(p);
        } else if (starts_with(name, "queries_")) {
            (void)read_queries_jsonl(p);
        } else if (starts_with(name, "answer_")) {
            const std::string text = slurp(p);
            (void)parse_target_anchor(text);
            (void)parse_predicted_id(text);
        } else if (starts_with(name, "json_")) {
            if (auto j = parse_lenient_json(slurp(p))) (void)j->dump();
        } else {
            return "no reader for this prefix";
        }
    } catch (const Error& e) {
        // A clean error names the input, so a user can tell which file was bad.
        const bool text_input = starts_with(name, "answer_") || starts_with(name, "json_");
        if (text_input) return std::string("parsers of model answers must not throw: ") + e.what();
        if (std::string(e.what()).find(name) == std::string::npos)
            return std::string("error does not name the file: ") + e.what();
    } catch (const std::exception& e) {
        return std::string("not an sg::Error: ") + e.what();
    }
    return "";
}
} // namespace

TEST_CASE("fuzz findings: every kept input gives a result or a clean sg::Error", "[fuzz][scene][vlm]") {
    REQUIRE(fs::is_directory(kDir));
    int inputs = 0;
    for (const auto& e : fs::directory_iterator(kDir)) {
        if (!e.is_regular_file()) continue;
        ++inputs;
        INFO(e.path().filename().string());
        CHECK(run(e.path()).empty());
    }
    CHECK(inputs >= 7);
}

TEST_CASE("fuzz findings: PLY counts and indices that are not whole numbers are refused by name",
          "[fuzz][scene]") {
    CHECK_THROWS_WITH(read_ply(kDir / "ply_list_length_1e106.ply"), Catch::Contains("invalid list length"));
    CHECK_THROWS_WITH(read_ply(kDir / "ply_nan_face_index.ply"),
                      Catch::Contains("face 0") && Catch::Contains("vertex index nan"));
    CHECK_THROWS_WITH(read_ply(kDir / "ply_duplicate_vertex_element.ply"),
                      Catch::Contains("line 10") && Catch::Contains("'vertex' is declared twice"));
    // An element with no properties and a count of 2^64-1 is stepped over at once instead of walked.
    CHECK(read_ply(kDir / "ply_empty_element_huge_count.ply").positions.size() == 1);
}

TEST_CASE("fuzz findings: a JSON number beyond double range is an sg::Error naming the file",
          "[fuzz][scene]") {
    CHECK_THROWS_WITH(read_olt(kDir / "olt_number_overflow.json"),
                      Catch::Contains("olt_number_overflow.json") && Catch::Contains("invalid JSON"));
    CHECK_THROWS_AS(read_olt_text("[1e999]", "objects.json"), Error);
}

// Found by fuzz_queries: a number like 1e999 raised nlohmann's out_of_range, which escaped as a non-sg
// exception.
TEST_CASE("fuzz findings: a query line with a number beyond double range is an sg::Error", "[fuzz][eval]") {
    test::TempDir dir("fuzz_queries");
    const auto path = dir / "q.jsonl";
    test::write_file(path, R"({"id": "q", "scene_id": "s", "utterance": "u", "target_id": 1, "x": 1e999})"
                           "\n");
    CHECK_THROWS_AS(read_queries_jsonl(path), Error);
}

// Found by fuzz_nr3d: a target_id that is not valid UTF-8 made the reader's own error message (json::dump
// of the value) throw nlohmann's type_error instead of recording a problem.
TEST_CASE("fuzz findings: an Nr3D row with a non-UTF-8 target id is a problem not an exception",
          "[fuzz][eval]") {
    const auto path = kDir / "known" / "nr3d_invalid_utf8_target_id.csv";
    REQUIRE(fs::exists(path));
    CHECK_NOTHROW(read_nr3d_csv(path));
}
