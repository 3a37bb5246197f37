// Counts heap allocations (a test executable linking alloc_counter.cpp replaces the global operator new),
// so tests can assert that a frame, a formation or a sampling allocates nothing.
#pragma once

#include <cstddef>

namespace coverbal::testing {

std::size_t allocation_count();
// Bytes allocated by operator new and not yet freed (malloc's usable sizes).
std::size_t live_bytes();

// Allocations since construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  std::size_t count() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace coverbal::testing
