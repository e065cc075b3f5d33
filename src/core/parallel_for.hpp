#pragma once
// The library's parallel loop (over stations, conditions or sections). Private to src/: a public
// header with OpenMP pragmas would warn in users' builds without OpenMP.
#include <cstddef>
#include <exception>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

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

// The threads a parallel_for called here would run on: OpenMP's team size, or 1 inside another
// parallel region (which runs it on the calling thread) and without OpenMP.
inline std::size_t parallel_threads() {
#ifdef _OPENMP
  return omp_in_parallel() ? 1 : static_cast<std::size_t>(omp_get_max_threads());
#else
  return 1;
#endif
}

}  // namespace seastrip::core
