#include "allocation_counter.hpp"

#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define SEASTRIP_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SEASTRIP_TEST_SANITIZED 1
#endif
#endif

namespace {
// Per thread, so that other threads (the OpenMP pool, the test runner) do not count; constinit
// so that reading it inside malloc allocates nothing itself.
constinit thread_local std::size_t thread_allocations = 0;
}  // namespace

#ifndef SEASTRIP_TEST_SANITIZED
// glibc's own entry points (exported by every glibc since 2.2.5): the replacements below count
// and forward to them.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  ++thread_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++thread_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  ++thread_allocations;
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++thread_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++thread_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** result, std::size_t alignment, std::size_t size) {
  ++thread_allocations;
  void* pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr && size != 0) return ENOMEM;
  *result = pointer;
  return 0;
}
void free(void* pointer) { __libc_free(pointer); }
}
#endif

namespace seastrip::testing {

AllocationCounter::AllocationCounter() : start_(thread_allocations) {}
AllocationCounter::~AllocationCounter() = default;
std::size_t AllocationCounter::count() const noexcept { return thread_allocations - start_; }
bool AllocationCounter::available() noexcept {
#ifdef SEASTRIP_TEST_SANITIZED
  return false;
#else
  return true;
#endif
}

}  // namespace seastrip::testing
