#pragma once
/// \file
/// A directory that keeps the sections' radiation data of the time domain between runs
/// (`seastrip simulate --cache DIR`): the 2D sections' radiation coefficients on the memory's
/// frequency grid (memory::RadiationData from compute_radiation_coefficients: added mass,
/// damping and a_inf; any other data a RadiationData holds are kept too), which a ship's
/// radiation memory is built from and which do not depend on the speed, the waves or the time
/// step. One netCDF file per section, named by a hash of everything the data depend on (the
/// section's panels, the solver's options, the frequencies) and of the build (version and git
/// describe). A file is used only when its full key and its build match; any other file is
/// ignored and replaced, so an input change or a new build recomputes what it must and nothing
/// else. Files are written atomically; a directory that cannot be written, or a damaged file, is
/// reported in warnings() and the data are computed.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "seastrip/memory/strip_memory.hpp"

namespace seastrip::io::detail {
class CacheDirectory;
}

namespace seastrip::io {

class DirectoryRadiationStore final : public memory::SectionRadiationStore {
 public:
  /// Creates `directory` when it does not exist; InputError (naming it) when it cannot, or when it
  /// is a file.
  explicit DirectoryRadiationStore(std::filesystem::path directory);
  ~DirectoryRadiationStore() override;
  [[nodiscard]] std::shared_ptr<const memory::RadiationData> load(const std::string& key) override;
  void save(const std::string& key, const memory::RadiationData& data) override;
  /// What went wrong reading or writing files (each with the file and the reason).
  [[nodiscard]] std::vector<std::string> warnings() const;
  /// The file that holds (or would hold) `key`.
  [[nodiscard]] std::filesystem::path file_of(const std::string& key) const;

 private:
  std::unique_ptr<detail::CacheDirectory> files_;
};

}  // namespace seastrip::io
