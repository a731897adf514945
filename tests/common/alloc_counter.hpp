// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Counting replacements of the global operator new/delete, plus Eigen's run-time malloc check
// (EIGEN_RUNTIME_NO_MALLOC, set per test target in tests/CMakeLists.txt and tests/mimo/CMakeLists.txt). Link alloc_counter.cpp (the
// replacements, in their own translation unit) into the test executable. Usage:
//   alloc_counter::NoAllocScope g; <code that must not allocate>; EXPECT_EQ(g.release(), 0);
// (assert after release(): gtest itself allocates).
#include <Eigen/Core>
#include <atomic>
#include <cstddef>

namespace alloc_counter {
/// operator new calls so far (defined with the replacements in alloc_counter.cpp).
extern std::atomic<long> g_news;
}  // namespace alloc_counter

namespace alloc_counter {
/// Counts operator new calls while alive and forbids Eigen heap allocation (asserts in Eigen).
class NoAllocScope {
 public:
  NoAllocScope() : start_(g_news.load()) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~NoAllocScope() { release(); }
  /// Ends the scope early; returns the number of operator new calls inside it.
  long release() {
    if (!done_) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
      Eigen::internal::set_is_malloc_allowed(true);
#endif
      count_ = g_news.load() - start_;
      done_ = true;
    }
    return count_;
  }

 private:
  long start_ = 0, count_ = 0;
  bool done_ = false;
};
}  // namespace alloc_counter
