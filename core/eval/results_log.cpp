#include "eval/results_log.h"

#include "util/atomic_file.h"
#include "eval/record_check.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/json_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace sg {

namespace {
std::string read_all(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path.string(), "cannot read");
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string record_line(const nlohmann::json& record) {
    return record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

bool blank(const std::string& line) {
    return line.find_first_not_of(" \t\r") == std::string::npos;
}
} // namespace

std::string result_id(const nlohmann::json& record) {
    const auto& id = record.at("id");
    return id.is_string() ? id.get<std::string>() : id.dump();
}

std::filesystem::path attempts_path(const std::filesystem::path& results) {
    return results.parent_path() / "attempts.jsonl";
}

ResultsFile read_results_file(const std::filesystem::path& path, BadResultLine bad) {
    const std::string text = read_all(path);
    ResultsFile out;
    std::map<std::string, size_t> slot;
    size_t begin = 0;
    for (size_t n = 1; begin < text.size(); ++n) {
        const size_t newline = text.find('\n', begin);
        const bool terminated = newline != std::string::npos;
        const std::string line = text.substr(begin, terminated ? newline - begin : std::string::npos);
        begin = terminated ? newline + 1 : text.size();
        if (blank(line)) continue;
        const std::string where = path.string() + ":" + std::to_string(n);
        // Bounded depth and size (util/json_file.h): a hand-edited line nested 200k deep is a bad line,
        // not a stack overflow.
        nlohmann::json j = try_parse_json(line);
        std::string why;
        if (j.is_discarded())
            why = "not valid JSON, or nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
        else if (!j.is_object() || !j.contains("id") || j["id"].is_null())
            why = "no \"id\"";
        else
            try {
                check_result_record(j, where); // a field of the wrong type, named
            } catch (const Error& e) {
                why = e.what();
            }
        if (!why.empty()) {
            if (!terminated) { // the last write of a killed run
                out.partial_tail = true;
                break;
            }
            if (bad == BadResultLine::Throw)
                throw Error(where, "not a result record (line " + std::to_string(n) + ": " + why +
                                       "); resume that run (--resume) to repair the file");
            out.problems.push_back(where + ": not a result record (" + why + ")");
            continue;
        }
        const std::string id = result_id(j);
        if (auto it = slot.find(id); it != slot.end()) {
            out.superseded.push_back(std::move(out.records[it->second]));
            out.records[it->second] = std::move(j);
            out.lines[it->second] = n;
        } else {
            slot[id] = out.records.size();
            out.records.push_back(std::move(j));
            out.lines.push_back(n);
        }
    }
    return out;
}

std::vector<nlohmann::json> read_final_records(const std::filesystem::path& path) {
    return read_results_file(path).records;
}

ResultsLog::ResultsLog(std::filesystem::path path, bool resume) : path_(std::move(path)) {
    const std::string ctx = path_.string();
    std::error_code ec;
    const bool exists = std::filesystem::exists(path_, ec);
    if (exists && !resume && std::filesystem::file_size(path_, ec) > 0)
        throw Error(ctx,
                    "already holds results; pass --resume to continue that run, or choose another --out");
    if (exists && resume) {
        require_size_at_most(path_, kMaxJsonLinesFileBytes, "a results file");
        const std::string text = read_all(path_);
        const size_t end = text.empty() || text.back() == '\n' ? text.size() : text.rfind('\n') + 1;
        if (end != text.size()) {
            // The last write of a killed run: the query it belonged to runs again.
            if (::truncate(path_.c_str(), off_t(end)) != 0)
                throw Error(ctx, std::string("cannot cut the partial last line: ") + std::strerror(errno));
            repaired_tail_ = true;
        }
        const ResultsFile file = read_results_file(path_, BadResultLine::Skip);
        for (const auto& p : file.problems)
            problems_.push_back(p + "; its query runs again");
        for (const auto& r : file.records) {
            const std::string id = result_id(r);
            ids_.insert(id);
            previous_[id] = r;
        }
        repeated_ = !file.superseded.empty() || !file.problems.empty();
    }
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
    open_for_append(!resume);
    if (repeated_) try {
            compact();
        } catch (const Error& e) { // the file still reads right: its readers take each id's last line
            problems_.push_back(std::string(e.what()) + " (not compacted to one line per query yet)");
        }
}

ResultsLog::~ResultsLog() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsLog::open_for_append(bool truncate) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644);
    if (fd_ < 0) throw Error(path_.string(), std::string("cannot write: ") + std::strerror(errno));
}

void ResultsLog::append(const nlohmann::json& record) {
    const std::string line = record_line(record);
    const std::string id = result_id(record);
    std::lock_guard lock(mutex_);
    if (!failure_.empty()) throw Error(path_.string(), failure_);
    struct stat before {};
    const bool known_size = ::fstat(fd_, &before) == 0;
    size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            failure_ = std::string("cannot append a result: ") + std::strerror(errno);
            // A partial line would be cut on --resume anyway; cutting it now keeps the file whole.
            if (done > 0 && known_size && ::ftruncate(fd_, before.st_size) != 0) {
            }
            throw Error(path_.string(), failure_);
        }
        done += size_t(n);
    }
    if (!ids_.insert(id).second) repeated_ = true;
}

size_t ResultsLog::kept() const {
    std::lock_guard lock(mutex_);
    return ids_.size();
}

void ResultsLog::compact(const std::vector<std::string>& order) {
    std::lock_guard lock(mutex_);
    if (!repeated_) return;
    const ResultsFile file = read_results_file(path_, BadResultLine::Skip);
    if (!file.superseded.empty()) {
        // Attempts first: a kill between the two writes leaves the superseded lines in both files, and
        // the next compaction adds none of them twice.
        const auto attempts = attempts_path(path_);
        std::string kept_text;
        std::set<std::string> known;
        if (std::filesystem::exists(attempts)) {
            kept_text = read_all(attempts);
            if (!kept_text.empty() && kept_text.back() != '\n') kept_text.resize(kept_text.rfind('\n') + 1);
            std::istringstream lines(kept_text);
            for (std::string l; std::getline(lines, l);)
                known.insert(l + "\n");
        }
        for (const auto& r : file.superseded)
            if (std::string l = record_line(r); known.insert(l).second) kept_text += l;
        write_file_atomic_shared(attempts, kept_text);
    }
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < file.records.size(); ++i)
        index[result_id(file.records[i])] = i;
    std::vector<bool> written(file.records.size(), false);
    std::string text;
    for (const auto& id : order)
        if (auto it = index.find(id); it != index.end() && !written[it->second]) {
            text += record_line(file.records[it->second]);
            written[it->second] = true;
        }
    for (size_t i = 0; i < file.records.size(); ++i)
        if (!written[i]) text += record_line(file.records[i]);
    write_file_atomic_shared(path_, text);
    open_for_append(false); // the rename left the old descriptor on the replaced file
    repeated_ = false;
}

} // namespace sg
