#pragma once
// results.jsonl of an evaluation: one JSON object per finished query, appended with a single write()
// and flushed, so a killed run leaves at most one partial last line. Opening for resume cuts that
// partial line off (the query runs again) and hands back the finished records.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace sg {

class ResultsLog {
  public:
    // resume: keep and read what is there; otherwise the file must not hold results yet (finished
    // work is never overwritten by accident) and is created empty.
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
    // Records the file holds: those found on opening plus those appended since.
    [[nodiscard]] size_t kept() const;

  private:
    std::filesystem::path path_;
    int fd_ = -1;
    mutable std::mutex mutex_;
    size_t appended_ = 0;
    std::string failure_; // the first write error; non-empty: no more appends
    std::map<std::string, nlohmann::json> previous_;
    std::vector<std::string> problems_;
    bool repaired_tail_ = false;
};

} // namespace sg
