#pragma once
/// \file
/// Atomic output: results are written to a temporary file beside the target and renamed into
/// place only when complete, so an interrupted run never leaves a truncated result file.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace seastrip::io {

/// Writes `path` atomically with `writer`, which fills a text stream. Throws std::runtime_error
/// naming the file on any I/O failure; the target is untouched in that case.
void write_text_file_atomically(const std::filesystem::path& path,
                                const std::function<void(std::ostream&)>& writer);

/// A CSV result: the first line is the provenance comment "# seastrip 0.2.0 (git 62346b3)"
/// (core/version.hpp; CSV readers skip it as a comment: pandas `comment='#'`, numpy, MATLAB
/// `readtable(..., 'CommentStyle', '#')`), then what `writer` writes. Atomic as above.
void write_csv_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);

/// Temporary sibling path for writers that need a file name (netCDF): call `commit()` when the
/// file is complete; the destructor removes the temporary file if `commit()` was not reached.
class AtomicPath {
 public:
  explicit AtomicPath(std::filesystem::path target);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  [[nodiscard]] const std::filesystem::path& temporary() const noexcept { return temporary_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace seastrip::io
