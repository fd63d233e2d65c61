#pragma once
// results.jsonl of an evaluation: one JSON object per finished query, appended with a single write()
// and flushed, so a killed run leaves at most one partial last line. A query that runs again (a failed
// request that --resume answers) appends its new record after the old one; compaction then leaves one
// line per query in results.jsonl, moving the superseded lines to attempts.jsonl beside it. It happens
// when a resumed run opens the file and when a run ends (finished or stopped), by an atomic rewrite,
// so a kill at any moment leaves a file that resumes. Every reader goes through read_results_file,
// which keeps the last record of each id, so even an uncompacted file reads as one record per query.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace sg {

// What a results.jsonl holds.
struct ResultsFile {
    std::vector<nlohmann::json> records;    // final: the last line of each id, in the order ids first appear
    std::vector<size_t> lines;              // each record's 1-based line in the file
    std::vector<nlohmann::json> superseded; // earlier lines of an id that appears again, in file order
    std::vector<std::string> problems;      // lenient reading: lines that were no record, skipped
    bool partial_tail = false;              // a last line without newline that is no record: skipped
};

// Strict: a line that is not a JSON object with an "id" throws sg::Error naming the file and line
// ("results.jsonl:3"); lenient: it is listed in problems and skipped. Either way a partial last line
// (no newline: the write of a killed run) is skipped. A missing file throws.
enum class BadResultLine { Throw, Skip };
ResultsFile read_results_file(const std::filesystem::path& path, BadResultLine bad = BadResultLine::Throw);
// The final records only, strictly read: one per query id, what summary, merge, figure, diff, the
// inspector and Python read.
std::vector<nlohmann::json> read_final_records(const std::filesystem::path& path);
// A record's id as a key: the string, or another JSON value's text.
std::string result_id(const nlohmann::json& record);
// attempts.jsonl beside a results.jsonl.
std::filesystem::path attempts_path(const std::filesystem::path& results);

class ResultsLog {
  public:
    // resume: keep and read what is there (compacting it); otherwise the file must not hold results yet
    // (finished work is never overwritten by accident) and is created empty.
    ResultsLog(std::filesystem::path path, bool resume);
    ~ResultsLog();
    ResultsLog(const ResultsLog&) = delete;
    ResultsLog& operator=(const ResultsLog&) = delete;

    // Records already in the file, by id (the last one wins if an id repeats).
    [[nodiscard]] const std::map<std::string, nlohmann::json>& previous() const { return previous_; }
    // Lines that were not whole records (a partial tail is repaired, not reported).
    [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }
    [[nodiscard]] bool repaired_tail() const { return repaired_tail_; }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

    // Thread-safe. A failed write (ENOSPC, EIO, EFBIG) is cut back off the file, so it still holds only
    // whole records, and throws sg::Error; every later append throws too, since the disk that refused
    // one record should not get the next one glued to a gap.
    void append(const nlohmann::json& record);
    // Queries the file holds a record of: those found on opening plus those appended since.
    [[nodiscard]] size_t kept() const;

    // One line per query: superseded lines go to attempts.jsonl (each once, however often this runs),
    // the final records are rewritten atomically, those whose id is in order first and in that order,
    // the others after them as they were. Nothing to do when no id repeats. Throws sg::Error (the file
    // is then left as it was, which still reads correctly). Not concurrent with append().
    void compact(const std::vector<std::string>& order = {});

  private:
    void open_for_append(bool truncate);

    std::filesystem::path path_;
    int fd_ = -1;
    mutable std::mutex mutex_;
    std::set<std::string> ids_; // every id in the file
    bool repeated_ = false;     // an id was appended twice: compact() has work
    std::string failure_;       // the first write error; non-empty: no more appends
    std::map<std::string, nlohmann::json> previous_;
    std::vector<std::string> problems_;
    bool repaired_tail_ = false;
};

} // namespace sg
