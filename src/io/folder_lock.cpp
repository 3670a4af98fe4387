#include "folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <mutex>
#include <utility>

#include "viabot/io/output_error.hpp"

namespace viabot {
namespace {

// The folders this process holds, by (device, inode): a second open and
// flock() of the same folder would conflict with the first one's.
struct Held {
  std::mutex mutex;
  std::map<std::pair<dev_t, ino_t>, std::weak_ptr<const FolderLock>> locks;
};

Held& held() {
  static Held h;
  return h;
}

}  // namespace

std::shared_ptr<const FolderLock> FolderLock::acquire(const std::filesystem::path& dir, InProcess in_process) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return nullptr;  // what follows reports the folder's own problem
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    return nullptr;
  }
  const std::pair<dev_t, ino_t> key{st.st_dev, st.st_ino};
  Held& h = held();
  const std::lock_guard<std::mutex> guard(h.mutex);
  if (auto it = h.locks.find(key); it != h.locks.end()) {
    if (auto shared = it->second.lock()) {
      ::close(fd);
      if (in_process == InProcess::kRefuse) {
        throw OutputError("output directory '" + dir.string() +
                          "' is being written by this process already (a run or a sweep into it that has not "
                          "finished); wait for it to finish, or choose another folder");
      }
      return shared;
    }
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) {
      throw OutputError("output directory '" + dir.string() +
                        "' is being written by another viabot process (a run, a sweep or a plot); wait for it to "
                        "finish, or choose another folder");
    }
    return nullptr;
  }
  auto lock = std::make_shared<const FolderLock>(fd, st.st_dev, st.st_ino);
  h.locks[key] = lock;
  return lock;
}

FolderLock::~FolderLock() {
  ::close(fd_);  // first: the folder is free by the time its entry goes
  Held& h = held();
  const std::lock_guard<std::mutex> guard(h.mutex);
  const auto it = h.locks.find({device_, inode_});
  if (it != h.locks.end() && it->second.expired()) h.locks.erase(it);
}

}  // namespace viabot
