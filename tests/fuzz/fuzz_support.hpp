#pragma once
// What every fuzz target shares: the input as text, and the outcomes that are a correct answer
// to a hostile input (an InputError naming the problem, a NumericalError with a hint). Anything
// else that escapes (another exception, a crash, a leak, undefined behaviour) is a bug that
// libFuzzer, AddressSanitizer or UBSan report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "seastrip/core/error.hpp"

namespace seastrip::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

template <class Run>
int expect_clean_outcome(Run&& run) {
  try {
    run();
  } catch (const InputError&) {
  } catch (const NumericalError&) {
  }
  return 0;
}

}  // namespace seastrip::fuzz
