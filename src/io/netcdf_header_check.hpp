#pragma once
// Private to the io module: a bounds check of a netCDF classic header before netCDF-C reads it.
#include <cstdint>
#include <filesystem>

namespace seastrip::io::detail {

/// Throws InputError when `file` (of `size` bytes) starts with a netCDF classic header (CDF-1,
/// CDF-2 or CDF-5) whose counts, lengths or dimension ids do not fit the file. Returns true for a
/// consistent classic header, false for any other format (netCDF-4/HDF5 is left to the library).
bool check_netcdf_classic_header(const std::filesystem::path& file, std::uint64_t size);

}  // namespace seastrip::io::detail
