#pragma once
// Counts the heap allocations of the calling thread (malloc, calloc, realloc and the aligned
// forms: Eigen allocates by malloc, operator new by malloc too) while a counter is alive. The
// counting replaces the C library's allocation functions in the test executable that links
// tests/support/allocation_counter.cpp; under AddressSanitizer, which replaces them itself,
// nothing is counted and `available()` is false.
#include <cstddef>

namespace seastrip::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations on this thread since construction.
  [[nodiscard]] std::size_t count() const noexcept;
  /// Whether this build counts (false under AddressSanitizer).
  [[nodiscard]] static bool available() noexcept;

 private:
  std::size_t start_ = 0;
};

}  // namespace seastrip::testing
