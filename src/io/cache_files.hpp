#pragma once
// Private to the io module: what the caches of `--cache DIR` share (io/radiation_cache.hpp for the
// sections' radiation data, io/strip_hydrodynamics_cache.hpp for a ship's strip hydrodynamics).
// One netCDF file per key, named by a hash of the key and of the build; a file is used only when
// its full key and its build match, so that an input change or a new build recomputes what it
// must. Files are written atomically; what cannot be read or written becomes a warning and the
// data are computed (the cache is an optimisation, never a failure).
#include <fmt/format.h>

#include <complex>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "netcdf_reader.hpp"
#include "netcdf_writer.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io::detail {

/// The bytes as lower-case hexadecimal digits (a key kept as a text attribute).
[[nodiscard]] std::string hex(const std::string& bytes);

/// Arrays defined in a file being written, put once the definitions end.
class PendingArrays {
 public:
  explicit PendingArrays(NetcdfWriter& file) : file_(file) {}
  /// A double array of `shape` (row-major `values`), dimensions named name_0, name_1, ...; an empty
  /// array is left out (a zero-length dimension would be netCDF's unlimited one).
  void add(const std::string& name, const std::vector<std::size_t>& shape, std::vector<double> values);
  /// Complex values as the two arrays name_re and name_im.
  void add_complex(const std::string& name, const std::vector<std::size_t>& shape, const std::vector<std::complex<double>>& values);
  /// A 1-D string array (left out when empty).
  void add_strings(const std::string& name, std::vector<std::string> values);
  /// Ends the definitions, puts every array and closes the file.
  void write_and_close(const std::string& what);

 private:
  NetcdfWriter& file_;
  std::vector<std::pair<int, std::vector<double>>> arrays_;
  std::vector<std::pair<int, std::vector<std::string>>> strings_;
};

/// `name`'s values, a whole number of items of `per_item` doubles (none when the file has no such
/// variable); InputError otherwise.
[[nodiscard]] std::vector<double> read_array(const NetcdfReader& file, const std::string& name, std::size_t per_item);
/// name_re and name_im as complex values, a whole number of items of `per_item`.
[[nodiscard]] std::vector<std::complex<double>> read_complex_array(const NetcdfReader& file, const std::string& name, std::size_t per_item);

/// The directory of a cache and its files `<prefix>_<hash>.nc`.
class CacheDirectory {
 public:
  /// Creates `directory` when it does not exist; InputError (naming it) when it cannot, or when it
  /// is a file.
  CacheDirectory(std::filesystem::path directory, std::string prefix);
  [[nodiscard]] std::filesystem::path file_of(const std::string& key) const;
  /// `read(file)` of the key's file when it exists and carries this build and this key; nothing
  /// otherwise. A file that cannot be read is a warning naming `what`.
  template <class Data, class Read>
  std::optional<Data> load(const std::string& key, const std::string& what, Read&& read) {
    const auto path = file_of(key);
    std::lock_guard lock(mutex_);  // netCDF-C is not thread-safe
    if (!std::filesystem::exists(path)) return std::nullopt;
    try {
      const NetcdfReader file(path);
      if (!carries(file, key)) return std::nullopt;  // another build, or (a hash collision) another key
      return read(file);
    } catch (const std::exception& e) {
      warnings_.push_back(fmt::format("cache file {} could not be read ({}); {} computed again", path.string(), e.what(), what));
      return std::nullopt;
    }
  }
  /// `write(file)` into a new file for the key (its build and key attributes already written),
  /// which then atomically replaces the key's file; a failure is a warning.
  template <class Write>
  void save(const std::string& key, const std::string& provenance, Write&& write) {
    const auto path = file_of(key);
    std::lock_guard lock(mutex_);
    try {
      save_file(path, key, provenance, write);
    } catch (const std::exception& e) {
      warnings_.push_back(fmt::format("cache file {} could not be written ({})", path.string(), e.what()));
    }
  }
  [[nodiscard]] std::vector<std::string> warnings() const;

 private:
  [[nodiscard]] static bool carries(const NetcdfReader& file, const std::string& key);
  template <class Write>
  static void save_file(const std::filesystem::path& path, const std::string& key, const std::string& provenance, Write& write);
  std::filesystem::path directory_;
  std::string prefix_;
  mutable std::mutex mutex_;
  std::vector<std::string> warnings_;
};

/// Writes a cache file's provenance, the build and the key (the attributes `carries` checks).
void begin_cache_file(NetcdfWriter& file, const std::string& key, const std::string& provenance);

template <class Write>
void CacheDirectory::save_file(const std::filesystem::path& path, const std::string& key, const std::string& provenance, Write& write) {
  AtomicPath target(path);
  {
    NetcdfWriter file(target.temporary(), path);
    begin_cache_file(file, key, provenance);
    write(file);
  }
  target.commit();
}

}  // namespace seastrip::io::detail
