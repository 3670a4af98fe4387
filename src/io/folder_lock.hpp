#pragma once
// One writing process per output folder. Two runs into one folder would each
// clean the other's temporaries and could leave one's summary beside the
// other's trajectory: a folder that looks complete and is not one run's.
// FolderLock is flock() on the folder itself, held while an OutputDirectory
// of this process lives and released by the kernel when the process ends,
// however it ends. Within one process the lock is shared with a reopen (a
// run that draws its plot and replay reopens its own folder) but not with a
// second create() (two threads running into one folder, each with its own
// OutputDirectory, would be the two runs above). A file system without
// flock() (some network ones) is not guarded.
#include <filesystem>
#include <memory>
#include <sys/types.h>

namespace viabot {

class FolderLock {
 public:
  /// Whether a holder in this process may share the lock: a run's plot
  /// reopens the run's own folder, but a second command that fills a
  /// folder anew would delete what the first one is writing.
  enum class InProcess { kShare, kRefuse };

  /// This process's lock on `dir`, taken now or (kShare) shared with the
  /// holder in this process; null where the folder cannot be opened or
  /// locked. Throws OutputError if another process holds it, or (kRefuse)
  /// a holder in this process.
  static std::shared_ptr<const FolderLock> acquire(const std::filesystem::path& dir,
                                                   InProcess in_process = InProcess::kShare);

  FolderLock(int fd, dev_t device, ino_t inode) : fd_(fd), device_(device), inode_(inode) {}
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  int fd_;
  dev_t device_;
  ino_t inode_;
};

}  // namespace viabot
