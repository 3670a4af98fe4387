#pragma once
// A file that appears under its final name only when complete: written to a
// hidden temporary `.NAME.viabot-tmp-PID` in the same folder, renamed onto
// NAME by commit(). Destroying it uncommitted removes the temporary.
// Every system call's result is checked; failures throw IoFailure with the
// path and strerror(errno).
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string_view>

namespace viabot {

class AtomicFile {
 public:
  /// Counts the files open in one output folder (see OutputDirectory).
  using OpenCounter = std::shared_ptr<int>;

  /// Creates the temporary for `dir/name`; `name` is already checked.
  AtomicFile(const std::filesystem::path& dir, std::string_view name, OpenCounter counter);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void write(std::string_view bytes);
  /// Flushes, closes and renames onto the final name; then calls the
  /// function given to after_commit(), if any.
  void commit();
  /// `f` runs once the file is in place under its final name (the output
  /// folder lists a name there whose file replaced a user's: not before,
  /// so that a kill in between never lists the user's file).
  void after_commit(std::function<void()> f) { after_commit_ = std::move(f); }
  bool committed() const { return file_ == nullptr && committed_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// The hidden temporary, for a library that must open the file by name
  /// itself (PathFileWriter); nothing may be written through write() then.
  const std::filesystem::path& temporary_path() const { return temp_; }

  /// The temporary name used for `name` by this process.
  static std::string temporary_name(std::string_view name);
  /// True for names that look like any process's temporary.
  static bool is_temporary_name(std::string_view name);

 private:
  [[noreturn]] void fail(const char* what, int err);
  void discard() noexcept;

  std::filesystem::path final_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  OpenCounter counter_;
  std::function<void()> after_commit_;
};

}  // namespace viabot
