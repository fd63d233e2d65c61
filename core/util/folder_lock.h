#pragma once
// An exclusive claim on an output folder for the life of a run. Two evaluations appending to one
// results.jsonl both "succeeded" with every record twice; with the claim the second is refused at once
// and told which process holds the folder. flock() locks are released by the kernel when the holder
// exits, however it exits, so a killed run never leaves a stale lock behind (the file itself stays).
#include <filesystem>

namespace sg {

class FolderLock {
  public:
    // Creates the folder if needed and locks <dir>/.seeground.lock, writing this process's pid into
    // it. Throws sg::Error naming the folder and the holder's pid when another process has it.
    explicit FolderLock(const std::filesystem::path& dir);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    static constexpr const char* kFileName = ".seeground.lock";

  private:
    int fd_ = -1;
};

} // namespace sg
