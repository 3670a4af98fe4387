#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "viabot/io/output_error.hpp"

namespace viabot {
namespace {
constexpr std::string_view kTempInfix = ".viabot-tmp-";
// Large enough that a trajectory row costs no system call.
constexpr std::size_t kBufferSize = 1 << 16;
}  // namespace

std::string AtomicFile::temporary_name(std::string_view name) {
  std::string temp(1, '.');
  temp.append(name).append(kTempInfix).append(std::to_string(::getpid()));
  return temp;
}

bool AtomicFile::is_temporary_name(std::string_view name) {
  return !name.empty() && name.front() == '.' && name.find(kTempInfix) != std::string_view::npos;
}

AtomicFile::AtomicFile(const std::filesystem::path& dir, std::string_view name, OpenCounter counter)
    : final_(dir / std::string(name)), temp_(dir / temporary_name(name)), counter_(std::move(counter)) {
  // O_EXCL|O_NOFOLLOW: a file or symbolic link planted at the temporary name
  // is never written through. A leftover of this very process id (a killed
  // earlier run that had the same pid) is removed once and retried.
  int fd = -1;
  for (int attempt = 0; attempt < 2 && fd < 0; ++attempt) {
    fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST && attempt == 0) ::unlink(temp_.c_str());
  }
  if (fd < 0) fail("cannot create", errno);
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    fail("cannot open", err);
  }
  std::setvbuf(file_, nullptr, _IOFBF, kBufferSize);
  if (counter_) ++*counter_;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
    ::unlink(temp_.c_str());
    if (counter_) --*counter_;
  }
}

void AtomicFile::fail(const char* what, int err) {
  discard();
  std::string reason = std::strerror(err);
  if (err == ENOSPC || err == EFBIG || err == EDQUOT) reason += " (the disk or the file-size limit is full)";
  throw IoFailure(std::string(what) + " output file '" + final_.string() + "' (writing '" + temp_.string() +
                  "'): " + reason);
}

void AtomicFile::write(std::string_view bytes) {
  if (file_ == nullptr) throw IoFailure("output file '" + final_.string() + "' is already closed");
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("cannot write", errno);
}

void AtomicFile::commit() {
  if (file_ == nullptr) throw IoFailure("output file '" + final_.string() + "' is already closed");
  if (std::fflush(file_) != 0) fail("cannot write", errno);
  std::FILE* f = file_;
  file_ = nullptr;
  if (counter_) --*counter_;
  if (std::fclose(f) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    file_ = nullptr;
    throw IoFailure("cannot close output file '" + temp_.string() + "': " + std::strerror(err));
  }
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    throw IoFailure("cannot rename '" + temp_.string() + "' onto '" + final_.string() + "': " + std::strerror(err));
  }
  committed_ = true;
  if (after_commit_) after_commit_();
}

}  // namespace viabot
