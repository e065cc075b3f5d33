#pragma once
// Private to io. netCDF-4 files are HDF5 files; reading one, netCDF-C probes for optional
// attributes (the quantization ones, for instance) and HDF5 reports each absent one on its
// error stack. netCDF-C turns HDF5's automatic printing of that stack off when it initialises,
// but HDF5 (thread-safe build, as Debian's) keeps that setting per thread: on any other thread,
// an OpenMP worker loading a cache file, every probe printed a page of "HDF5-DIAG" to stderr
// (480 pages for a cached `simulate` on 2 threads). netCDF's own error codes still report real
// failures. Known upstream: Unidata/netcdf-c issue 3193.

namespace seastrip::io::detail {

/// Turns HDF5's automatic error-stack printing off for the calling thread, as netCDF-C does for
/// the thread that initialises it; once per thread, before its first netCDF call.
void quiet_hdf5_diagnostics_on_this_thread();

}  // namespace seastrip::io::detail
