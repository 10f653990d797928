// Output paths checked and reserved before a run's first event: the folder exists and takes a
// new file, the target is a regular file or nothing (never a directory or a device), and an
// exclusive lock (flock on "<lock path>") is held for the run's lifetime, so that a second run on
// the same output is refused instead of silently replacing the first one's result.
#pragma once
#include <string>

namespace shaker {

// InputError (naming `path`) unless `path` can be written by renaming a new file onto it: its
// folder exists and is a folder, and `path` is absent or (with `overwrite` true) a regular file.
// `what` names the file in messages ("output", "checkpoint").
void check_output_path(const std::string& path, bool overwrite, const std::string& what);

// An exclusive lock on `lock_path` (created, with this process's id written into it, which also
// proves the folder takes a file's data), released and removed on destruction. InputError naming
// `path` (the output it guards) when another process holds it or the folder takes no file.
class OutputLock {
 public:
  OutputLock(const std::string& path, const std::string& lock_path);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& lock_path() const { return lock_path_; }

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace shaker
