// SPDX-License-Identifier: BSD-3-Clause
// The trace CSV's numbers are printf's: the fast formatting (std::to_chars where the library has
// it) gives the same text as "%.6g" and "%.4f" on random doubles of every magnitude and the
// special values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "nanfsmc/sim/trace_csv.hpp"

TEST(TraceCsv, NumbersAreThoseOfPrintf) {
  std::mt19937_64 gen(20261215);
  std::uniform_real_distribution<double> mant(-30, 30);
  std::uniform_int_distribution<int> expo(-1074, 1023);
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-5, 123456.5, 1234565.0, 9.9999995, std::numeric_limits<double>::max(),
                            -std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 200000; ++i) xs.push_back(i % 2 ? mant(gen) : std::ldexp(mant(gen), expo(gen)));
  for (double x : xs)
    for (bool fixed : {false, true}) {
      char ref[512];
      std::snprintf(ref, sizeof ref, fixed ? ",%.4f" : ",%.6g", x);
      std::string s;
      nanfsmc::detail::append_number(s, ',', x, fixed ? 4 : 6, fixed);
      ASSERT_EQ(s, ref) << "x = " << x;
    }
}
