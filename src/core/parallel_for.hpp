#pragma once
// The library's parallel loop (over stations, conditions or sections). Private to src/: a public
// header with OpenMP pragmas would warn in users' builds without OpenMP.
#include <cstddef>
#include <exception>
#include <vector>

namespace seastrip::core {

// Runs body(i) for i in [0, count) in parallel (OpenMP, dynamic schedule), collecting exceptions
// and rethrowing the lowest index's after the loop (exceptions may not leave a parallel region).
// Inside another parallel region it runs on the calling thread alone (OpenMP's nesting default).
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

}  // namespace seastrip::core
