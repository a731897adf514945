// SPDX-License-Identifier: BSD-3-Clause
// The 1 h soak (tests/sim/soak_loop.hpp, soak_schedule(1)) on the calibrated rig: the robust
// preset's weights stay bounded and flat and it recovers within 60 s of the reference becoming
// reachable and of the sensor coming back. Checks boundedness and recovery, not timing.
#include <gtest/gtest.h>

#include "nanfsmc/presets/robust.hpp"
#include "soak_loop.hpp"

using namespace nanfsmc;

TEST(Soak, RobustPresetStaysBoundedAndRecoversInOneHour) {
  const auto sched = soak::soak_schedule(1);
  const CoupledTank<double> plant;
  const auto rig = paper::calibrated_rig<double>(1);
  paper::NanfsmcController<double> robust_c(robust::nanfsmc<double>());
  const auto r = soak::run(robust_c, plant, rig, sched);
  paper::NanfsmcController<double> faithful_c(paper::nanfsmc<double>());
  const auto f = soak::run(faithful_c, plant, rig, sched);
  ASSERT_EQ(r.periods.size(), 6u);
  EXPECT_TRUE(r.finite);
  EXPECT_TRUE(f.finite);
  EXPECT_LE(r.max_w_norm, robust::kWMax * (1 + 1e-12));
  // flat after the first period: no period's max exceeds 1.25 x the second period's
  for (std::size_t i = 2; i < r.periods.size(); ++i)
    EXPECT_LE(r.periods[i].max_w_norm, 1.25 * r.periods[1].max_w_norm) << "period " << i;
  ASSERT_EQ(r.recovery_s.size(), 2u);
  EXPECT_LE(r.recovery_s[0], 60.0) << "after the unreachable reference";
  EXPECT_LE(r.recovery_s[1], 60.0) << "after the stuck sensor";
  // the faithful law winds up during the unreachable reference and does not recover in 60 s
  EXPECT_GT(f.max_w_norm, 2 * r.max_w_norm);
  EXPECT_GT(f.recovery_s[0], 60.0);
  for (const auto& p : r.periods) std::printf("robust   t0 %6.0f s  max||w|| %7.2f  std(u) %5.2f  at limit %5.3f  IAE %8.1f\n", p.t0_s, p.max_w_norm, p.std_u, p.share_at_limit, p.iae);
  for (const auto& p : f.periods) std::printf("faithful t0 %6.0f s  max||w|| %7.2f  std(u) %5.2f  at limit %5.3f  IAE %8.1f\n", p.t0_s, p.max_w_norm, p.std_u, p.share_at_limit, p.iae);
  std::printf("recovery robust %.1f / %.1f s, faithful %.1f / %.1f s\n", r.recovery_s[0], r.recovery_s[1], f.recovery_s[0], f.recovery_s[1]);
}
