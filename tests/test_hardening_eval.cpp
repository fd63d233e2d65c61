// An evaluation against what the machine and other processes can do to it: a disk that fills up, a second
// run into the same folder, and query files whose text is not UTF-8. Through the real executable.
#include "cli_runner.h"
#include "eval/results_log.h"
#include "scene_test_files.h"
#include "util/error.h"
#include "util/folder_lock.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <fstream>
#include <regex>
#include <set>
#include <sys/resource.h>
#include <unistd.h>

using namespace sg;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(SG_SOURCE_DIR) / "data" / "scenes";

std::string q(const std::filesystem::path& p) {
    std::string quoted = "'";
    quoted += p.string();
    quoted += '\'';
    return quoted;
}

// The shipped bedroom's objects as the OLT folder and its queries, copied `copies` times (unique ids).
std::filesystem::path bedroom_queries(const test::TempDir& dir, int copies) {
    std::filesystem::create_directories(dir / "olt");
    std::filesystem::copy_file(kScenes / "synth_bedroom_01" / "objects.json",
                               dir / "olt" / "synth_bedroom_01.json");
    std::ifstream in(kScenes / "synth_bedroom_01" / "queries.jsonl");
    std::vector<nlohmann::json> all;
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) all.push_back(nlohmann::json::parse(line));
    const auto path = dir / "queries.jsonl";
    std::ofstream out(path);
    for (int c = 0; c < copies; ++c)
        for (auto j : all) {
            j["id"] = j["id"].get<std::string>() + "#" + std::to_string(c);
            out << j.dump() << "\n";
        }
    return path;
}

std::vector<nlohmann::json> lines_of(const std::filesystem::path& file) {
    std::vector<nlohmann::json> out;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
        out.push_back(nlohmann::json::parse(line)); // throws on a partial or broken line
    return out;
}
} // namespace

TEST_CASE("a full disk stops the run cleanly, keeps whole records, and --resume finishes it",
          "[hardening][eval][disk]") {
    test::TempDir dir("hard_disk");
    const auto queries = bedroom_queries(dir, 4); // 120 queries, some 150 KB of records
    const auto out = dir / "run";
    const std::string eval =
        "eval --queries " + q(queries) + " --olt " + q(dir / "olt") + " --out " + q(out) + " --jobs 3";
    // A size-limited file stands in for a full disk: writes past 64 KB fail with EFBIG (SIGXFSZ ignored,
    // as a program that handles write errors would see ENOSPC).
    auto r = test::run_cli_env("ulimit -f 64 && trap '' XFSZ &&", eval);
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Catch::Contains("cannot append a result") && Catch::Contains("--resume"));
    CHECK_THAT(r.output, !Catch::Contains("terminate"));
    std::smatch m;
    REQUIRE(std::regex_search(r.output, m, std::regex(R"((\d+) of 120 results are kept)")));
    const size_t kept = std::stoul(m[1].str());
    const auto before = lines_of(out / "results.jsonl"); // whole lines only, or this throws
    CHECK(before.size() == kept);
    CHECK(kept > 0);
    CHECK(kept < 120);

    r = test::run_cli(eval + " --resume");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains(std::to_string(kept) + " resumed"));
    const auto after = lines_of(out / "results.jsonl");
    CHECK(after.size() == 120);
    std::set<std::string> ids;
    for (const auto& rec : after)
        ids.insert(rec["id"].get<std::string>());
    CHECK(ids.size() == 120);
}

TEST_CASE("ResultsLog: a failed write is cut off, and every later append fails too",
          "[hardening][eval][disk]") {
    test::TempDir dir("hard_log");
    const auto path = dir / "results.jsonl";
    ResultsLog log(path, false);
    nlohmann::json record = {{"id", "x"}, {"pad", std::string(1000, 'p')}};
    // This process's files may not grow past 10 KB while the limit is on: the tenth record is cut short.
    rlimit old{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 10000;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string error;
    size_t appended = 0;
    for (; appended < 20 && error.empty(); ++appended)
        try {
            record["id"] = "x" + std::to_string(appended); // kept() counts queries, one id each
            log.append(record);
        } catch (const Error& e) {
            error = e.what();
        }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    CHECK_THAT(error, Catch::Contains("results.jsonl: cannot append a result: File too large"));
    CHECK(log.kept() == 9);
    CHECK(lines_of(path).size() == 9); // the partial tenth line was cut off again
    CHECK_THROWS_WITH(log.append(record), Catch::Contains("File too large")); // even with room again
    CHECK(lines_of(path).size() == 9);
}

TEST_CASE("a second run into the same --out is refused, naming the first one's pid",
          "[hardening][eval][lock]") {
    test::TempDir dir("hard_lock");
    const auto queries = bedroom_queries(dir, 1);
    const auto out = dir / "run";
    const std::string eval = "eval --queries " + q(queries) + " --olt " + q(dir / "olt") + " --out " + q(out);
    {
        const FolderLock held(out); // this test process stands in for the first run
        for (const char* extra : {"", " --resume"}) {
            const auto r = test::run_cli(eval + extra);
            INFO(r.output);
            CHECK(r.exit_code == 1);
            CHECK_THAT(r.output, Catch::Contains("in use by another seeground run (pid " +
                                                 std::to_string(::getpid()) + ")"));
        }
        CHECK(!std::filesystem::exists(out / "results.jsonl")); // refused before anything was written
        CHECK(!std::filesystem::exists(out / "config.json"));
        CHECK_THROWS_WITH(FolderLock(out), Catch::Contains("in use")); // also within one process
    }
    const auto r = test::run_cli(eval); // released with its holder
    INFO(r.output);
    CHECK(r.exit_code == 0);
}

TEST_CASE("Nr3D CSV with a byte order mark and Latin-1 bytes: valid JSON out, resume finds every id",
          "[hardening][eval][utf8]") {
    test::TempDir dir("hard_utf8");
    std::filesystem::create_directories(dir / "olt");
    std::filesystem::copy_file(kScenes / "synth_bedroom_01" / "objects.json",
                               dir / "olt" / "synth_bedroom_01.json");
    const auto csv = dir / "nr3d.csv";
    test::write_file(csv, "\xEF\xBB\xBF"
                          "assignmentid,stimulus_id,utterance,correct_guess,scan_id,instance_type,target_id\n"
                          "caf\xE9,synth_bedroom_01-bed-1-3,the b\xFF"
                          "ed,True,synth_bedroom_01,bed,3\n"
                          "a2,synth_bedroom_01-door-1-0,the door,True,synth_bedroom_01,door,0\n");
    const auto out = dir / "run";
    const std::string eval = "eval --queries " + q(csv) + " --olt " + q(dir / "olt") + " --out " + q(out);
    auto r = test::run_cli(eval);
    INFO(r.output);
    REQUIRE(r.exit_code == 0); // at 1819a42: "no 'stimulus_id' column"
    const auto records = lines_of(out / "results.jsonl");
    REQUIRE(records.size() == 2);
    CHECK(records[0]["id"] == "nr3d_caf\xEF\xBF\xBD");
    CHECK(records[0]["utterance"] == "the b\xEF\xBF\xBD"
                                     "ed");
    CHECK(std::filesystem::exists(out / "summary.json"));

    r = test::run_cli(eval + " --resume");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("0 queries run, 2 resumed"));
    CHECK(lines_of(out / "results.jsonl").size() == 2); // nothing rerun, nothing duplicated
}
