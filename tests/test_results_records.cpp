// results.jsonl holds one record per query: the shared reader keeps the last line of each id, and the
// log compacts a file whose ids repeat (a failed query that a resume ran again) on opening and at the
// end of a run, the superseded lines going to attempts.jsonl once each.
#include "eval/results_log.h"
#include "scene_test_files.h"
#include "util/error.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sg;

namespace {
void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}
std::vector<std::string> lines_of(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}
std::vector<std::string> ids_of(const std::vector<nlohmann::json>& records) {
    std::vector<std::string> out;
    for (const auto& r : records)
        out.push_back(r["id"]);
    return out;
}
const std::string kRetried = R"({"id": "a", "failed": true, "try": 1}
{"id": "b", "failed": false, "try": 1}
{"id": "a", "failed": true, "try": 2}
{"id": "c", "failed": false, "try": 1}
{"id": "a", "failed": false, "try": 3}
)";
} // namespace

TEST_CASE("read_results_file: the last record of each id, in first-seen order, the rest superseded",
          "[records]") {
    test::TempDir dir("records_read");
    write(dir / "results.jsonl", kRetried + R"({"id": "d", "fai)");
    const ResultsFile f = read_results_file(dir / "results.jsonl");
    CHECK(ids_of(f.records) == std::vector<std::string>{"a", "b", "c"});
    CHECK(f.records[0]["try"] == 3);
    CHECK(f.lines == std::vector<size_t>{5, 2, 4});
    REQUIRE(f.superseded.size() == 2);
    CHECK(f.superseded[0]["try"] == 1);
    CHECK(f.superseded[1]["try"] == 2);
    CHECK(f.partial_tail);
    CHECK(ids_of(read_final_records(dir / "results.jsonl")) == std::vector<std::string>{"a", "b", "c"});

    write(dir / "bad.jsonl", "{\"id\": \"a\"}\n[1, 2]\n{\"id\": \"b\"}\n");
    CHECK_THROWS_WITH(read_results_file(dir / "bad.jsonl"),
                      Catch::Contains("bad.jsonl:2") && Catch::Contains("not a result record"));
    const ResultsFile lenient = read_results_file(dir / "bad.jsonl", BadResultLine::Skip);
    CHECK(lenient.records.size() == 2);
    REQUIRE(lenient.problems.size() == 1);
    CHECK_THAT(lenient.problems[0], Catch::Contains("bad.jsonl:2"));
    CHECK_THROWS_WITH(read_results_file(dir / "none.jsonl"), Catch::Contains("none.jsonl"));
}

TEST_CASE("ResultsLog: resuming a file with repeated ids leaves one line per id, attempts kept once",
          "[records]") {
    test::TempDir dir("records_resume");
    const auto path = dir / "results.jsonl";
    write(path, kRetried);
    {
        ResultsLog log(path, true);
        CHECK(log.kept() == 3);
        CHECK(log.previous().at("a")["try"] == 3);
        // Compacted on opening, before anything is appended.
        CHECK(lines_of(path).size() == 3);
        CHECK(lines_of(dir / "attempts.jsonl").size() == 2);
        log.append({{"id", "b"}, {"failed", false}, {"try", 2}}); // b runs again
        log.append({{"id", "e"}, {"failed", false}, {"try", 1}});
        CHECK(lines_of(path).size() == 5); // appended as they finish: a kill here still resumes
        log.compact({"e", "c", "b", "a"});
        CHECK(ids_of(read_results_file(path).records) == std::vector<std::string>{"e", "c", "b", "a"});
        CHECK(read_results_file(path).superseded.empty());
        log.append({{"id", "f"}}); // the log still appends after the rewrite, to the new file
    }
    CHECK(ids_of(read_final_records(path)) == std::vector<std::string>{"e", "c", "b", "a", "f"});
    const auto attempts = lines_of(dir / "attempts.jsonl");
    REQUIRE(attempts.size() == 3);
    CHECK(nlohmann::json::parse(attempts[2])["id"] == "b");
    CHECK(nlohmann::json::parse(attempts[2])["try"] == 1);

    // A kill between writing attempts.jsonl and replacing results.jsonl: the next compaction finds the
    // superseded lines already kept and adds none of them twice.
    write(path, kRetried);
    write(dir / "attempts.jsonl", "");
    { ResultsLog log(path, true); }
    REQUIRE(lines_of(dir / "attempts.jsonl").size() == 2);
    write(path, kRetried);
    { ResultsLog log(path, true); }
    CHECK(lines_of(dir / "attempts.jsonl").size() == 2);
    CHECK(lines_of(path).size() == 3);
}

TEST_CASE("ResultsLog: lines that are no record are dropped by the compaction that reruns them",
          "[records]") {
    test::TempDir dir("records_bad");
    const auto path = dir / "results.jsonl";
    write(path, "{\"id\": \"a\"}\nnot json\n{\"id\": \"b\"}\n{\"id\": \"c\", \"par");
    {
        ResultsLog log(path, true);
        CHECK(log.repaired_tail());
        REQUIRE(log.problems().size() == 1);
        CHECK_THAT(log.problems()[0], Catch::Contains("results.jsonl:2") && Catch::Contains("runs again"));
        CHECK(log.kept() == 2);
    }
    CHECK(lines_of(path).size() == 2);
    CHECK_NOTHROW(read_results_file(path)); // strict readers (merge, figure, diff) read it again
}
