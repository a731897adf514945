// SPDX-License-Identifier: BSD-3-Clause
// step() does not allocate: every global operator new is counted (tests/common/alloc_counter) and
// Eigen's own allocator is switched off (EIGEN_RUNTIME_NO_MALLOC asserts on any Eigen heap use).
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "nanfsmc/nanfsmc.hpp"

using namespace nanfsmc;

namespace {
template <typename Controller, typename Scalar>
long allocations_during_steps(Controller& c) {
  c.step(Scalar(10), Scalar(0), Scalar(0.01));  // warm-up outside the counted region
  Scalar y = 0;
  alloc_counter::NoAllocScope scope;
  for (int k = 0; k < 3000; ++k) {  // crosses the 11 s start-up switch
    const Scalar meas = (k % 97 == 0) ? Scalar(NAN) : y;  // bad samples too
    const auto r = c.step(Scalar(10), meas, Scalar(0.01));
    y += Scalar(0.01) * (Scalar(0.3) * r.command - Scalar(0.02) * y);
  }
  c.step(Scalar(10), y, Scalar(-1));  // bad dt
  return scope.release();
}
}  // namespace

TEST(NoAlloc, CountingAllocatorSeesAllocations) {  // the instrument works
  alloc_counter::NoAllocScope scope;
  void* p = ::operator new(16);  // a direct call: a new-expression may be elided by the compiler
  const long n = scope.release();
  ::operator delete(p);
  EXPECT_EQ(n, 1);
}

TEST(NoAlloc, NanfsmcStep) {
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  paper::NanfsmcController<float> f(paper::nanfsmc<float>());
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}

TEST(NoAlloc, AnsmcStep) {
  paper::AnsmcController<double> c(paper::ansmc<double>());
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  paper::AnsmcController<float> f(paper::ansmc<float>());
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}

TEST(NoAlloc, PidStep) {
  Pid<double> c(paper::pid<double>(1));
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  Pid<float> f(paper::pid<float>(1));
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}
