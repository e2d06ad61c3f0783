// The writer's lock of a results database: one writing process at a time, released by its death.
#pragma once

#include <filesystem>
#include <string>

namespace ctvsim::store {

// An exclusive lock on the results database PATH, held for the life of the object by an flock(2)
// on the lock file PATH + ".ctvsim-lock", which records the holder's PID, host and command.
//
// Why a lock file and flock: the kernel releases the lock when the holder dies, however it dies
// (kill -9 included), so there is no stale lock to clean up; the file can be read by the process
// that is refused, to name the holder; and it is separate from SQLite's own locks, which in WAL mode
// must stay shared so that `ctvsim report` can read while a run writes.
class DatabaseLock {
 public:
  // Takes the lock of PATH for HOLDER (e.g. "ctvsim run"); throws StoreError (bad_input) naming the
  // holder's PID and host when another process holds it, or the lock file when it is not a regular
  // file of ctvsim's or cannot be created.
  DatabaseLock(const std::filesystem::path& path, const std::string& holder);
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;
  DatabaseLock(DatabaseLock&& other) noexcept;
  DatabaseLock& operator=(DatabaseLock&&) = delete;
  // Removes the lock file and releases the lock.
  ~DatabaseLock();

  // Returns the lock file of the database PATH.
  static std::filesystem::path lock_file(const std::filesystem::path& path);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace ctvsim::store
