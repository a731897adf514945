// SPDX-License-Identifier: BSD-3-Clause
// RBF network, Eqs. (6)-(8), against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "nanfsmc/core/rbf_network.hpp"
#include "nanfsmc/presets/paper.hpp"

using namespace nanfsmc;

template <typename T>
class RbfTyped : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(RbfTyped, Scalars);

TYPED_TEST(RbfTyped, ActivationsAndOutputMatchHandComputedValues) {
  using S = TypeParam;
  using Net = RbfNetwork<S, 2, 3>;
  typename Net::Params p;
  p.centres << 0, 1, 0,  //
      0, 0, 1;
  p.rho << 1, 0.5, 2;
  Net net(p);
  typename Net::Input x(S(0.5), S(0.5));
  const auto h = net.activations(x);
  // ||x - c||^2 = 0.5 for all three; h = exp(-0.5 / (2 rho^2))
  const S tol = std::is_same<S, float>::value ? S(1e-6) : S(1e-14);
  EXPECT_NEAR(h(0), std::exp(S(-0.25)), tol);
  EXPECT_NEAR(h(1), std::exp(S(-1.0)), tol);
  EXPECT_NEAR(h(2), std::exp(S(-0.0625)), tol);
  typename Net::Weights w(S(1), S(2), S(3));
  net.set_weights(w);
  EXPECT_NEAR(net.output(h), S(0.7788007830714049 + 2 * 0.36787944117144233 + 3 * 0.9394130628134758), 10 * tol);
  EXPECT_NEAR(net.output_at(x), net.output(h), tol);
  // At a centre the activation is exactly 1.
  EXPECT_EQ(net.activations(typename Net::Input(S(1), S(0)))(1), S(1));
}

TYPED_TEST(RbfTyped, PaperGridLayoutAndWidths) {
  using S = TypeParam;
  const auto p = paper::rbf<S>();
  // 5 x 3 grid, first input slowest: columns (e_bar, e_bar_dot) = (-1,-0.1), (-1,0), (-1,0.1), (-0.5,-0.1) ...
  EXPECT_FLOAT_EQ(p.centres(0, 0), S(-1));
  EXPECT_FLOAT_EQ(p.centres(1, 0), S(-0.1));
  EXPECT_FLOAT_EQ(p.centres(1, 2), S(0.1));
  EXPECT_FLOAT_EQ(p.centres(0, 3), S(-0.5));
  EXPECT_FLOAT_EQ(p.centres(0, 14), S(1));
  EXPECT_FLOAT_EQ(p.centres(1, 14), S(0.1));
  for (int i = 0; i < 15; ++i) EXPECT_NEAR(p.rho(i) * p.rho(i), S(0.35), S(1e-6));
}

TEST(Rbf, DiagonalAndExplicitCentres) {
  using Net = RbfNetwork<double, 2, 5>;
  const auto c = Net::diagonal_centres(-1, 1);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(c(0, i), -1 + 0.5 * i);
    EXPECT_DOUBLE_EQ(c(1, i), c(0, i));
  }
  Net::Centres out;
  const auto err = Net::grid_centres({std::vector<double>{0, 1}, std::vector<double>{0, 1}}, out);
  ASSERT_FALSE(err.ok());  // 4 != 5
  EXPECT_STREQ(err.parameter, "grid_axes.product");
  EXPECT_EQ(err.value, 4.0);
}

TEST(Rbf, WeightsStartAtZero) {
  RbfNetwork<double, 2, 15> net(paper::rbf<double>());
  EXPECT_EQ(net.weights().squaredNorm(), 0.0);
  EXPECT_EQ(net.output_at({0.3, 0.01}), 0.0);
}
