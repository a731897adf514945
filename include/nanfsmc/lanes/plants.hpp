// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plants on lanes: N plants of one kind, each with its own parameters and state, integrated at
// once by the rig's RK4 (sim/rk4.hpp) on batches. Each is the scalar plant's arithmetic, operation
// for operation, so that a lane's state follows the scalar plant's bit for bit (without
// multiply-add contraction, as the lane controller).
//   LaneCoupledTank<N>: the coupled tank, Eq. (1)/(3):
//     x1_dot = (Kp u - b1 C1 sqrt(2 g x1)) / A1,  x2_dot = (b1 C1 sqrt(2 g x1) - b2 C2 sqrt(2 g x2)) / A2
// A lane plant has: Plant (the scalar plant type), State (an array of batches), derivative(x, u),
// project(x), project_lane(x, l), output(x).
#include <array>
#include <cstddef>

#include "nanfsmc/lanes/batch.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"

namespace nanfsmc::lanes {

/// N coupled tanks (plants/coupled_tank.hpp), one per lane.
template <int N>
class LaneCoupledTank {
 public:
  /// The scalar plant each lane reproduces.
  using Plant = CoupledTank<double>;
  /// One value per lane.
  using V = Batch<double, N>;
  /// The states x = (x1, x2) [cm] of every lane.
  using State = std::array<V, 2>;
  /// Number of lanes.
  static constexpr int lanes = N;

  /// The plants of the given parameters (each valid: Plant::validate).
  explicit LaneCoupledTank(const std::array<Plant::Params, std::size_t(N)>& p) {
    auto each = [&](auto f) { return gather<double, N>([&](int l) { return f(p[std::size_t(l)]); }); };
    bc1_ = each([](const Plant::Params& q) { return q.b1_cm2 * q.C1; });
    bc2_ = each([](const Plant::Params& q) { return q.b2_cm2 * q.C2; });
    g2_ = each([](const Plant::Params& q) { return 2.0 * q.g_cm_s2; });
    Kp_ = each([](const Plant::Params& q) { return q.Kp_cm3_s_V; });
    A1_ = each([](const Plant::Params& q) { return q.A1_cm2; });
    A2_ = each([](const Plant::Params& q) { return q.A2_cm2; });
    height_ = each([](const Plant::Params& q) { return q.height_cm; });
  }

  /// Eq. (1), per lane.
  State derivative(const State& x, const V& u) const {
    const V q1 = bc1_ * stdx::sqrt(g2_ * non_negative(x[0])), q2 = bc2_ * stdx::sqrt(g2_ * non_negative(x[1]));
    return {(Kp_ * u - q1) / A1_, (q1 - q2) / A2_};
  }
  /// y = x2 [cm].
  V output(const State& x) const { return x[1]; }
  /// Levels kept in [0, height_cm] (the scalar plant's cwiseMax(0).cwiseMin(height)).
  void project(State& x) const {
    for (auto& v : x) {
      v = select(v < V(0), V(0), v);
      v = select(height_ < v, height_, v);
    }
  }
  /// project() of lane l only (after a disturbance in that lane).
  void project_lane(State& x, int l) const {
    const auto k = std::size_t(l);
    for (auto& v : x) {
      double s = v[k];
      s = s < 0.0 ? 0.0 : s;
      s = height_[k] < s ? height_[k] : s;
      v[k] = s;
    }
  }

 private:
  static V non_negative(const V& x) { return select(x > V(0) || stdx::isnan(x), x, V(0)); }
  V bc1_, bc2_, g2_, Kp_, A1_, A2_, height_;
};

/// One classical RK4 step of length h of lane plants from x with input u held (sim/rk4.hpp, per lane).
template <typename LanePlant>
NANFSMC_LANES_FLATTEN typename LanePlant::State rk4_step(const LanePlant& plant, const typename LanePlant::State& x,
                                   const typename LanePlant::V& u, double h) {
  using V = typename LanePlant::V;
  using State = typename LanePlant::State;
  constexpr std::size_t n = std::tuple_size<State>::value;
  const V half(0.5 * h), full(h), sixth(h / 6.0);
  auto at = [&](const State& k, const V& f) {
    State y;
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + f * k[i];
    return y;
  };
  const State k1 = plant.derivative(x, u);
  const State k2 = plant.derivative(at(k1, half), u);
  const State k3 = plant.derivative(at(k2, half), u);
  const State k4 = plant.derivative(at(k3, full), u);
  State out;
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i] + sixth * (((k1[i] + V(2) * k2[i]) + V(2) * k3[i]) + k4[i]);
  plant.project(out);
  return out;
}

}  // namespace nanfsmc::lanes
