#include "hdf5_diagnostics.hpp"

#include <hdf5.h>

namespace seastrip::io::detail {

void quiet_hdf5_diagnostics_on_this_thread() {
  thread_local const bool quiet = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)quiet;
}

}  // namespace seastrip::io::detail
