// SPDX-License-Identifier: BSD-3-Clause
// Error indices and transients on signals with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/metrics/transients.hpp"

using namespace nanfsmc;

TEST(Metrics, ErrorIndicesOfAConstantError) {
  std::vector<double> t, r, y;
  for (int k = 0; k < 100; ++k) {  // 10 s at Ts = 0.1, e = 2
    t.push_back(0.1 * k);
    r.push_back(5);
    y.push_back(3);
  }
  const auto m = error_indices(t, r, y);
  EXPECT_NEAR(m.IAE, 20.0, 1e-12);
  EXPECT_NEAR(m.MAE, 2.0, 1e-12);
  EXPECT_NEAR(m.ISE, 40.0, 1e-12);
  EXPECT_NEAR(m.ITAE, 2.0 * 0.1 * 0.1 * 4950, 1e-9);  // sum t_k |e| Ts
  EXPECT_EQ(m.samples, 100u);
  const auto half = error_indices(t, r, y, 50);
  EXPECT_NEAR(half.IAE, 10.0, 1e-12);
  EXPECT_NEAR(total_variation(std::vector<double>{0, 1, -1, 2}), 6.0, 1e-15);
}

TEST(Metrics, TransientsOfASecondOrderStep) {
  // y = r1 (1 - e^{-zeta wn t} (cos wd t + zeta/sqrt(1-zeta^2) sin wd t)), from 10 to 17 at t = 100
  const double zeta = 0.3, wn = 0.2, wd = wn * std::sqrt(1 - zeta * zeta);
  std::vector<double> t, r, y;
  for (int k = 0; k < 30000; ++k) {
    const double tk = 0.01 * k;
    t.push_back(tk);
    r.push_back(tk < 100 ? 10 : 17);
    const double s = tk - 100;
    y.push_back(tk < 100 ? 10
                         : 10 + 7 * (1 - std::exp(-zeta * wn * s) * (std::cos(wd * s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * s))));
  }
  const auto tr = transients(t, r, y, {0.0, 100.0}, 0.5);
  ASSERT_EQ(tr.size(), 2u);
  const double Mp = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));  // peak overshoot ratio
  EXPECT_NEAR(tr[1].target, 17, 1e-12);
  EXPECT_NEAR(tr[1].peak, 17 + 7 * Mp, 1e-3);
  EXPECT_NEAR(tr[1].overshoot, 7 * Mp, 1e-3);
  // the first trough after the peak: 17 - 7 Mp^2
  EXPECT_NEAR(tr[1].trough, 17 - 7 * Mp * Mp, 1e-3);
  // settling: the envelope 7 e^{-zeta wn s}/sqrt(1-zeta^2) bounds it; check against a direct scan
  double last_out = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 100 && std::fabs(y[k] - 17) > 0.5) last_out = t[k];
  EXPECT_NEAR(tr[1].settling_s, last_out + 0.01 - 100, 1e-9);
  EXPECT_GT(tr[1].settling_s, 30);
  EXPECT_EQ(tr[0].settling_s, 0.0);  // already at 10
}

TEST(Metrics, TotalVariationOfTheCommandPerSegment) {
  std::vector<double> t{0, 1, 2, 3, 4, 5}, r{1, 1, 1, 2, 2, 2}, y{1, 1, 1, 2, 2, 2}, u{0, 1, 0, 3, 3, 1};
  const auto tr = transients(t, r, y, {0.0, 3.0}, 0.1, u);
  ASSERT_EQ(tr.size(), 2u);
  EXPECT_DOUBLE_EQ(tr[0].total_variation_command, 2.0);  // 0->1->0
  EXPECT_DOUBLE_EQ(tr[1].total_variation_command, 2.0);  // 3->3->1
  EXPECT_TRUE(std::isnan(transients(t, r, y, {0.0})[0].total_variation_command));
}

TEST(Metrics, TransientThatNeverSettlesIsNaN) {
  std::vector<double> t{0, 1, 2, 3}, r{1, 1, 1, 1}, y{0, 0, 0, 0};
  const auto tr = transients(t, r, y, {0.0}, 0.1);
  ASSERT_EQ(tr.size(), 1u);
  EXPECT_TRUE(std::isnan(tr[0].settling_s));
  EXPECT_TRUE(std::isnan(tr[0].peak));  // never reached the target
}
