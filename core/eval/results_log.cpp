#include "eval/results_log.h"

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
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}
} // namespace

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
        std::istringstream lines(text.substr(0, end));
        std::string line;
        for (size_t n = 1; std::getline(lines, line); ++n) {
            if (line.empty()) continue;
            try {
                const std::string where = ctx + ":" + std::to_string(n);
                auto j = parse_json_text(line, where);
                check_result_record(j, where);
                const std::string id = j.at("id").get<std::string>(); // before the move below
                previous_[id] = std::move(j);
            } catch (const Error& e) { // names the file and line itself
                problems_.push_back(std::string(e.what()) + "; its query runs again");
            } catch (const std::exception& e) {
                problems_.push_back(ctx + ":" + std::to_string(n) + ": not a result record (" + e.what() +
                                    "); its query runs again");
            }
        }
    }
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (resume ? 0 : O_TRUNC), 0644);
    if (fd_ < 0) throw Error(ctx, std::string("cannot write: ") + std::strerror(errno));
}

ResultsLog::~ResultsLog() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsLog::append(const nlohmann::json& record) {
    const std::string line = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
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
    ++appended_;
}

size_t ResultsLog::kept() const {
    std::lock_guard lock(mutex_);
    return previous_.size() + appended_;
}

} // namespace sg
