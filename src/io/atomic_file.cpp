#include "seastrip/io/atomic_file.hpp"

#include "seastrip/core/version.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace seastrip::io {

AtomicPath::AtomicPath(std::filesystem::path target) : target_(std::move(target)) {
  temporary_ = target_;
  temporary_ += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  if (target_.has_parent_path() && !std::filesystem::exists(target_.parent_path())) {
    throw std::runtime_error(fmt::format("{}: output directory '{}' does not exist",
                                         target_.string(), target_.parent_path().string()));
  }
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicPath::commit() {
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    throw std::runtime_error(
        fmt::format("{}: cannot move the finished output into place: {}", target_.string(), error.message()));
  }
  committed_ = true;
}

void write_text_file_atomically(const std::filesystem::path& path,
                                const std::function<void(std::ostream&)>& writer) {
  AtomicPath atomic(path);
  {
    std::ofstream stream(atomic.temporary());
    if (!stream) throw std::runtime_error(fmt::format("{}: cannot open for writing", path.string()));
    writer(stream);
    stream.flush();
    if (!stream) throw std::runtime_error(fmt::format("{}: write failed (disk full?)", path.string()));
  }
  atomic.commit();
}

void write_csv_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer) {
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "# " << version_string() << '\n';
    writer(out);
  });
}

}  // namespace seastrip::io
