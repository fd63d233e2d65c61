#include "util/folder_lock.h"

#include "util/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace sg {

namespace {
std::string holder_pid(int fd) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string pid(buf, n > 0 ? size_t(n) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' '))
        pid.pop_back();
    // The holder writes its pid just after it locks: a reader in between sees an empty file.
    return pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? "unknown" : pid;
}
} // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    // Said about the folder, not the lock file: "No such file or directory" for a folder that could not
    // be made read as if the run's own file were missing.
    if (ec)
        throw Error(dir.string(), "cannot create the output folder: " + ec.message() +
                                      " (is the folder above it writable?)");
    const std::filesystem::path path = dir / kFileName;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        const int e = errno;
        if (e == EACCES || e == EROFS || e == EPERM)
            throw Error(dir.string(), std::string("the output folder is not writable (") + std::strerror(e) +
                                          "): choose another --out");
        throw Error(path.string(), std::string("cannot create the run's lock file: ") + std::strerror(e));
    }
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        const std::string pid = err == EWOULDBLOCK ? holder_pid(fd_) : "";
        ::close(fd_);
        fd_ = -1;
        if (err == EWOULDBLOCK)
            throw Error(dir.string(), "in use by another seeground run (pid " + pid +
                                          "); wait for it to finish, or choose another --out");
        throw Error(path.string(), std::string("cannot lock: ") + std::strerror(err));
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    // Best effort: the lock is what counts, the pid only makes the refusal message helpful.
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_); // closing releases the lock
}

} // namespace sg
