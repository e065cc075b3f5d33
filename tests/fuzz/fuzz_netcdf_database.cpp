// Fuzz target: a netCDF hydrodynamic database (Capytaine's layout): the input written to a file
// and read. Seeds are netCDF-3 (classic) files, which the netCDF-C library parses itself.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "seastrip/io/hydrodynamic_database.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/seastrip_fuzz_" + std::to_string(::getpid()) + ".nc";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  seastrip::fuzz::expect_clean_outcome([&] { (void)seastrip::io::read_netcdf_database(path); });
  std::remove(path.c_str());
  return 0;
}
