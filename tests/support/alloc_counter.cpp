#include "alloc_counter.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_live{0};

void* counted(std::size_t n) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p) g_live.fetch_add(malloc_usable_size(p), std::memory_order_relaxed);
  return p;
}

void released(void* p) noexcept {
  if (p) g_live.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}
}  // namespace

namespace coverbal::testing {
std::size_t allocation_count() { return g_allocations.load(std::memory_order_relaxed); }
std::size_t live_bytes() { return g_live.load(std::memory_order_relaxed); }
}  // namespace coverbal::testing

// Every form of the unaligned operators is replaced, the nothrow ones included (the standard library's
// temporary buffers use them): an allocation by one form and a release by another must both be malloc's,
// or AddressSanitizer rightly reports a mismatch. (GCC takes the malloc/free pair inside replaced operators
// for a mismatch of its own.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (void* p = counted(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void operator delete(void* p) noexcept { released(p); }
void operator delete[](void* p) noexcept { released(p); }
void operator delete(void* p, std::size_t) noexcept { released(p); }
void operator delete[](void* p, std::size_t) noexcept { released(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { released(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { released(p); }
