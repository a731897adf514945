// SPDX-License-Identifier: BSD-3-Clause
// The MIMO step allocates nothing: counting operator new + Eigen's EIGEN_RUNTIME_NO_MALLOC check,
// on normal, saturated and faulty samples, for NANFSMC (with and without cross inputs), ANSMC and
// decentralized PID, double and float.
#include <gtest/gtest.h>

#include <limits>

#include "alloc_counter.hpp"
#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"

using namespace nanfsmc;

namespace {
template <typename Controller>
long allocations_in_steps(Controller& c) {
  using V = typename Controller::Vector;
  using S = typename Controller::Scalar;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  long total = 0;
  for (int k = 0; k < 3000; ++k) {
    V yd = V::Constant(S(10)), y = V::Constant(S(2) + S(0.003) * S(k));
    if (k % 97 == 0) y(0) = nan;             // fault path
    if (k % 211 == 0) yd(1) = S(1e6);         // saturation path
    alloc_counter::NoAllocScope guard;
    const auto r = c.step(yd, y, S(0.01));
    (void)r;
    total += guard.release();
  }
  return total;
}

}  // namespace

template <typename S>
class MimoNoAlloc : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(MimoNoAlloc, Scalars);

TYPED_TEST(MimoNoAlloc, Nanfsmc) {
  qts::NanfsmcController<TypeParam> c(qts::nanfsmc<TypeParam>(QtsSetting::nonminimum_phase));
  EXPECT_EQ(allocations_in_steps(c), 0);
}
TYPED_TEST(MimoNoAlloc, NanfsmcWithCrossInputs) {
  qts::NanfsmcCrossController<TypeParam> c(qts::nanfsmc_cross<TypeParam>(QtsSetting::minimum_phase));
  EXPECT_EQ(allocations_in_steps(c), 0);
}
TYPED_TEST(MimoNoAlloc, Ansmc) {
  qts::AnsmcController<TypeParam> c(qts::ansmc<TypeParam>(QtsSetting::minimum_phase));
  EXPECT_EQ(allocations_in_steps(c), 0);
}
TYPED_TEST(MimoNoAlloc, DecentralizedPid) {
  qts::PidController<TypeParam> c(qts::pid<TypeParam>(QtsSetting::minimum_phase));
  EXPECT_EQ(allocations_in_steps(c), 0);
}
TEST(MimoNoAlloc, CounterSeesAllocations) {  // the check can fail
  alloc_counter::NoAllocScope guard;
  void* volatile p = ::operator new(16);  // a direct call: not elided like a new-expression may be
  const long n = guard.release();
  ::operator delete(p);
  EXPECT_GE(n, 1);
}
