// Checking output paths and holding their locks (core/output_lock.hpp).
#include "core/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/interrupt.hpp"

namespace shaker {

namespace fs = std::filesystem;

void check_output_path(const std::string& path, bool overwrite, const std::string& what) {
  const fs::path p(path);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st))
    throw InputError(path, "", "the " + what + " path is a directory (give a file name)");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(path, "", "the " + what + " path is not a regular file (a device, pipe or socket); "
                               "--force replaces only regular files");
  if (fs::exists(st) && !overwrite)
    throw InputError(path, "", what + " file exists (use --force to overwrite it)");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const fs::file_status ds = fs::status(dir, ec);
  if (!fs::exists(ds)) throw InputError(path, "", "the " + what + " folder " + dir.string() + " does not exist");
  if (!fs::is_directory(ds)) throw InputError(path, "", dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(path, "", "the " + what + " folder " + dir.string() + " is not writable");
}

OutputLock::OutputLock(const std::string& path, const std::string& lock_path) : lock_path_(lock_path) {
  // A lock file removed by its holder between our open and our flock is not the one in the
  // folder any more: try again on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0)
      throw InputError(path, "", "cannot create the lock file " + lock_path + " (" + std::strerror(errno) +
                                     "): the output folder takes no new file");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      std::string holder;
      std::ifstream in(lock_path);
      std::getline(in, holder);
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw InputError(path, "", "another shaker run is using this output (lock " + lock_path +
                                       (holder.empty() ? std::string() : " held by process " + holder) + ")");
      throw InputError(path, "", "cannot lock " + lock_path + " (" + std::strerror(err) + ")");
    }
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::stat(lock_path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  if (fd_ < 0) throw InputError(path, "", "cannot lock " + lock_path + " (it keeps being replaced)");
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size()) ||
      ::fsync(fd_) != 0) {
    const int err = errno;
    ::unlink(lock_path_.c_str());
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "", "cannot write in the output folder (" + std::string(std::strerror(err)) +
                                   "; is the disk full?)");
  }
  register_file(lock_path_);
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  unregister_file(lock_path_);
  ::unlink(lock_path_.c_str());  // while still held: a waiting run then finds a new file
  ::close(fd_);
}

}  // namespace shaker
