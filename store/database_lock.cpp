// The writer's lock of a results database: an flock(2) on a lock file beside it.
#include "store/database_lock.hpp"

#include <cerrno>
#include <cstring>
#include <string_view>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "store/store_error.hpp"

namespace ctvsim::store {

namespace {

// How a ctvsim lock file begins; a file without it is not ctvsim's and is never overwritten.
constexpr std::string_view kLockTag = "ctvsim lock: ";

// How many times a lock file removed by its previous holder between open and flock is reopened.
constexpr int kLockAttempts = 16;

// Returns the text of the lock file open at FD (at most a few hundred bytes), without its newline.
std::string lock_file_text(int fd) {
  char buffer[512];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer, 0);
  std::string text(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) {
    text.pop_back();
  }
  return text;
}

// Returns this machine's host name.
std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) {
    return "unknown";
  }
  return name;
}

// Returns the "ctvsim lock: " line that names HOLDER running as this process on this host.
std::string holder_line(const std::string& holder) {
  return std::string(kLockTag) + holder + ", pid " + std::to_string(::getpid()) + " on host " + host_name() + "\n";
}

}  // namespace

std::filesystem::path DatabaseLock::lock_file(const std::filesystem::path& path) {
  return path.string() + ".ctvsim-lock";
}

DatabaseLock::DatabaseLock(const std::filesystem::path& path, const std::string& holder) : file_(lock_file(path)) {
  const std::string names = "results database '" + path.string() + "': lock file '" + file_.string() + "'";
  for (int attempt = 0; attempt < kLockAttempts; ++attempt) {
    // O_NOFOLLOW: a link is not followed; O_NONBLOCK: a FIFO does not block the open.
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw StoreError(StoreErrorKind::bad_input, names + " cannot be created or opened: " + std::strerror(errno));
    }
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
      ::close(fd);
      throw StoreError(StoreErrorKind::bad_input, names + " is not a regular file; remove it or use another database");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string text = lock_file_text(fd);
      ::close(fd);
      if (error != EWOULDBLOCK) {
        throw StoreError(StoreErrorKind::bad_input, names + " cannot be locked: " + std::strerror(error));
      }
      const std::string by = text.starts_with(kLockTag) ? text.substr(kLockTag.size()) : "another process";
      throw StoreError(StoreErrorKind::bad_input,
                       "results database '" + path.string() + "' is in use by " + by + " (lock file '" +
                           file_.string() + "'); wait until it ends, or choose another database");
    }
    // The previous holder removes the file when it ends: a lock on a removed file locks nothing.
    struct stat current {};
    if (::stat(file_.c_str(), &current) != 0 || current.st_ino != opened.st_ino || current.st_dev != opened.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string text = lock_file_text(fd);
    if (!text.empty() && !text.starts_with(kLockTag)) {
      ::close(fd);
      throw StoreError(StoreErrorKind::bad_input,
                       names + " exists and is not ctvsim's; it is left as it is: rename it or use another database");
    }
    const std::string line = holder_line(holder);
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
      const int error = errno;
      ::close(fd);
      throw StoreError(StoreErrorKind::bad_input, names + " cannot be written: " + std::strerror(error));
    }
    fd_ = fd;
    return;
  }
  throw StoreError(StoreErrorKind::bad_input, names + " keeps being removed by other processes; try again");
}

DatabaseLock::DatabaseLock(DatabaseLock&& other) noexcept
    : file_(std::move(other.file_)), fd_(std::exchange(other.fd_, -1)) {}

DatabaseLock::~DatabaseLock() {
  if (fd_ < 0) {
    return;
  }
  // Removed while still locked, so that a process that opened this file meanwhile sees it gone and reopens.
  struct stat opened {};
  struct stat current {};
  if (::fstat(fd_, &opened) == 0 && ::stat(file_.c_str(), &current) == 0 && opened.st_ino == current.st_ino &&
      opened.st_dev == current.st_dev) {
    ::unlink(file_.c_str());
  }
  ::close(fd_);
}

}  // namespace ctvsim::store
