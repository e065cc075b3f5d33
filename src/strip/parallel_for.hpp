#pragma once
// The strip module's parallel loop over stations or conditions.
#include <cstddef>
#include <exception>
#include <vector>

namespace seastrip::strip::detail {

// Runs body(i) for i in [0, count) in parallel (OpenMP, dynamic schedule), collecting exceptions
// and rethrowing the first after the loop (exceptions may not leave a parallel region).
template <class Body>
void parallel_for(std::size_t count, Body&& body) {
  std::vector<std::exception_ptr> errors(count);
#pragma omp parallel for schedule(dynamic)
  for (long index = 0; index < static_cast<long>(count); ++index) {
    const auto i = static_cast<std::size_t>(index);
    try {
      body(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace seastrip::strip::detail
