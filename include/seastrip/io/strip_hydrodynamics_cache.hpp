#pragma once
/// \file
/// A directory that keeps ships' strip hydrodynamics between runs (`seastrip rao --cache DIR`,
/// `seastrip sea --cache DIR`; strip/hydrodynamics_store.hpp says what is kept and what it
/// depends on). One netCDF file per key, `strip_<hash>.nc`, beside the sections' files of
/// `simulate --cache` (io/radiation_cache.hpp) when the directory is the same. A file is used only
/// when its full key and its build (version and git describe) match; any other file is ignored and
/// replaced, so an input change or a new build recomputes what it must. Files are written
/// atomically; a directory that cannot be written, or a damaged file, is reported in warnings()
/// and the hydrodynamics are computed.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/strip/hydrodynamics_store.hpp"

namespace seastrip::io {
namespace detail {
class CacheDirectory;
}

class DirectoryStripHydrodynamicsStore final : public strip::HydrodynamicsStore {
 public:
  /// Creates `directory` when it does not exist; InputError (naming it) when it cannot, or when it
  /// is a file.
  explicit DirectoryStripHydrodynamicsStore(std::filesystem::path directory);
  ~DirectoryStripHydrodynamicsStore() override;
  [[nodiscard]] std::optional<std::vector<strip::ConditionResult>> load(const std::string& key) override;
  void save(const std::string& key, const std::vector<strip::ConditionResult>& results) override;
  /// What went wrong reading or writing files (each with the file and the reason).
  [[nodiscard]] std::vector<std::string> warnings() const;
  /// The file that holds (or would hold) `key`.
  [[nodiscard]] std::filesystem::path file_of(const std::string& key) const;
  /// Result sets read from files (thread-safe, as load and save).
  [[nodiscard]] std::size_t loaded() const noexcept { return loaded_; }
  /// Result sets computed and saved (unless warnings() says the file could not be written).
  [[nodiscard]] std::size_t saved() const noexcept { return saved_; }

 private:
  std::unique_ptr<detail::CacheDirectory> files_;
  std::atomic<std::size_t> loaded_{0}, saved_{0};
};

}  // namespace seastrip::io
