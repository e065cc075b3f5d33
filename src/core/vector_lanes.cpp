#include "vector_lanes.hpp"

#include <atomic>

namespace seastrip::core::detail {
namespace {

std::atomic<bool> four_lane_kernels_allowed{true};

}  // namespace

bool four_lane_kernels() {
#if SEASTRIP_FOUR_LANE_BUILD
  static const bool processor_has_avx2 = __builtin_cpu_supports("avx2");
  return processor_has_avx2 && four_lane_kernels_allowed.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

void allow_four_lane_kernels(bool allowed) { four_lane_kernels_allowed.store(allowed, std::memory_order_relaxed); }

}  // namespace seastrip::core::detail
