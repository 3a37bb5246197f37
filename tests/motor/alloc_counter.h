// Counts heap allocations (the test executable replaces the global operator new), so tests can assert
// that a frame or a formation allocates nothing.
#pragma once

#include <atomic>
#include <cstddef>

namespace coverbal::motor::testing {

std::size_t allocation_count();

// Allocations since construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  std::size_t count() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace coverbal::motor::testing
