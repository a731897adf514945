// SPDX-License-Identifier: BSD-3-Clause
// N closed loops on lanes against N scalar run_closed_loop runs: every trace column bit for bit, on
// the paper's benchmarks with a different seed, controller, plant and rig in each lane.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>

#include "nanfsmc/lanes/closed_loop.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"

namespace {

using namespace nanfsmc;

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_trace(const Trace<double>& a, const Trace<double>& b, int lane) {
  ASSERT_EQ(a.t_s.size(), b.t_s.size()) << "lane " << lane;
  EXPECT_TRUE(same_bits(a.t_s, b.t_s)) << "t_s, lane " << lane;
  EXPECT_TRUE(same_bits(a.reference, b.reference)) << "reference, lane " << lane;
  EXPECT_TRUE(same_bits(a.output_true, b.output_true)) << "output_true, lane " << lane;
  EXPECT_TRUE(same_bits(a.output_measured, b.output_measured)) << "output_measured, lane " << lane;
  EXPECT_TRUE(same_bits(a.command, b.command)) << "command, lane " << lane;
  EXPECT_TRUE(same_bits(a.u_hat, b.u_hat)) << "u_hat, lane " << lane;
  EXPECT_TRUE(same_bits(a.u_sd, b.u_sd)) << "u_sd, lane " << lane;
  EXPECT_TRUE(same_bits(a.S, b.S)) << "S, lane " << lane;
  EXPECT_TRUE(same_bits(a.delta_bar, b.delta_bar)) << "delta_bar, lane " << lane;
  EXPECT_TRUE(same_bits(a.w, b.w)) << "w, lane " << lane;
  EXPECT_TRUE(same_bits(a.status, b.status)) << "status, lane " << lane;
  if (!same_bits(a.output_true, b.output_true))
    for (std::size_t k = 0; k < a.output_true.size(); ++k)
      if (a.output_true[k] != b.output_true[k]) {
        ADD_FAILURE() << "first difference of the level at sample " << k << ": " << a.output_true[k] << " vs " << b.output_true[k];
        break;
      }
}

template <typename C, int N>
void compare(int benchmark, std::uint64_t seed, bool vary) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::array<typename C::Params, N> cp;
  std::array<CoupledTank<double>, N> plants;
  std::array<CoupledTank<double>::Params, N> pp;
  std::array<Scenario<double>, N> sc;
  std::array<RigConfig<double>, N> rig;
  for (int l = 0; l < N; ++l) {
    const auto i = std::size_t(l);
    if constexpr (std::is_same_v<C, paper::NanfsmcController<double>>) cp[i] = paper::nanfsmc<double>();
    else cp[i] = paper::ansmc<double>();
    pp[i] = paper::coupled_tank<double>();
    sc[i] = paper::benchmark<double>(benchmark);
    rig[i] = paper::calibrated_rig<double>(seed * 100 + std::uint64_t(l));
    if (vary) {  // draws of the plant, the controller and the rig, as a robustness study makes
      pp[i].C1 *= 0.9 + 0.2 * U(rng);
      pp[i].C2 *= 0.9 + 0.2 * U(rng);
      pp[i].Kp_cm3_s_V *= 0.9 + 0.2 * U(rng);
      cp[i].law.Q_inv *= 0.5 + U(rng);
      cp[i].surface.k1 *= 0.5 + U(rng);
      rig[i].delay_s = 2.5 * U(rng);
      rig[i].noise_std = U(rng);
      if (l % 2 == 1) {
        rig[i].sensor_tau_s = 0.2 * U(rng);
        rig[i].pump_tau_s = 0.5 * U(rng);
        rig[i].pump_dead_zone = 0.3 * U(rng);
        rig[i].quantization = 0.05;
        rig[i].noise_tau_s = 0.1;
        rig[i].noise_per_output = 0.01;
      }
      if (l == 2) sc[i].initial_state = {5.0, 3.0};
    }
    plants[i] = CoupledTank<double>(pp[i]);
  }
  lanes::LaneSmc<C, N> lc;
  ASSERT_TRUE(lc.configure(cp).ok());
  const lanes::LaneCoupledTank<N> lp(pp);
  const auto traces = lanes::run_closed_loop_lanes(lp, plants, lc, sc, rig);
  for (int l = 0; l < N; ++l) {
    const auto i = std::size_t(l);
    C c(cp[i]);
    const auto ref = run_closed_loop(plants[i], c, sc[i], rig[i]);
    expect_same_trace(ref, traces[i], l);
  }
}

TEST(LaneClosedLoop, PaperBenchmarksSeedsPerLane) {
  compare<paper::NanfsmcController<double>, 4>(1, 1, false);
  compare<paper::NanfsmcController<double>, 4>(2, 2, false);
}
TEST(LaneClosedLoop, DrawsOfPlantControllerAndRigPerLane) {
  compare<paper::NanfsmcController<double>, 4>(2, 3, true);
  compare<paper::AnsmcController<double>, 4>(1, 4, true);
}
TEST(LaneClosedLoop, EightLanes) { compare<paper::NanfsmcController<double>, 8>(2, 5, true); }

TEST(LaneClosedLoop, LanesMustShareTheSampleTime) {
  using C = paper::NanfsmcController<double>;
  std::array<C::Params, 2> cp{paper::nanfsmc<double>(), paper::nanfsmc<double>()};
  std::array<CoupledTank<double>::Params, 2> pp{};
  std::array<CoupledTank<double>, 2> plants{};
  std::array<Scenario<double>, 2> sc{paper::benchmark<double>(1), paper::benchmark<double>(1)};
  std::array<RigConfig<double>, 2> rig{paper::calibrated_rig<double>(1), paper::calibrated_rig<double>(2)};
  rig[1].Ts_s = 0.02;
  lanes::LaneSmc<C, 2> lc;
  ASSERT_TRUE(lc.configure(cp).ok());
  const lanes::LaneCoupledTank<2> lp(pp);
  EXPECT_THROW(lanes::run_closed_loop_lanes(lp, plants, lc, sc, rig), std::invalid_argument);
  rig[1].Ts_s = 0.01;
  rig[1].noise_std = -1;
  try {
    lanes::run_closed_loop_lanes(lp, plants, lc, sc, rig);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lane 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("noise_std"), std::string::npos) << e.what();
  }
}

}  // namespace
