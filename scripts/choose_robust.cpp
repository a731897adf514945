// SPDX-License-Identifier: BSD-3-Clause
// Chooses the bounded-adaptation settings of presets/robust.hpp on a training set, then reports
// the committed preset on held-out seeds (README "Reliability"). Usage:
//   build/tests/choose_robust            (prints the candidate table, the choice and the held-out report)
// Training set: delays {1.5, 1.75, 2.0} s x noise {0.4, 0.55} cm x seeds 101-105, both benchmarks,
// plus the 1 h soak schedule on the six delay/noise pairs (seed 101).
// A candidate is admissible when, on every training soak, ||w|| stays flat (max of the last
// 10-min period <= 1.25 x max of the second one), every recovery (first return to within 1 cm) is <= 60 s and no command is NaN.
// Among the admissible ones, the lowest mean IAE (measured level, both benchmarks) wins.
// Held-out: seeds 1-5 on the calibrated rig (1.75 s, 0.55 cm), faithful paper preset vs robust.
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "nanfsmc/presets/robust.hpp"
#include "soak_loop.hpp"

using namespace nanfsmc;
using Ctrl = paper::NanfsmcController<double>;

namespace {
struct Candidate {
  std::string name;
  double sigma, nu, dead_zone, w_max;
};
struct Score {
  double iae_b1 = 0, iae_b2 = 0;
  bool admissible = true;
  double worst_recovery = 0, worst_flat = 0, max_w = 0;
};

Ctrl::Params params_of(const Candidate& c) {
  auto p = robust::nanfsmc<double>();
  p.law.sigma = c.sigma;
  p.law.nu = c.nu;
  p.law.dead_zone = c.dead_zone;
  p.law.w_max = c.w_max;
  return p;
}

double bench_iae(const Ctrl::Params& p, int which, double delay, double noise, std::uint64_t seed) {
  Ctrl c(p);
  const auto r = soak::run(c, CoupledTank<double>(paper::coupled_tank<double>()), paper::rig<double>(delay, noise, seed),
                           soak::benchmark(which));
  return r.iae_measured;
}

Score evaluate(const Candidate& cand) {
  const auto p = params_of(cand);
  Score s;
  int n = 0;
  for (double delay : {1.5, 1.75, 2.0})
    for (double noise : {0.4, 0.55}) {
      for (std::uint64_t seed = 101; seed <= 105; ++seed) {
        s.iae_b1 += bench_iae(p, 1, delay, noise, seed);
        s.iae_b2 += bench_iae(p, 2, delay, noise, seed);
        ++n;
      }
      Ctrl c(p);
      const auto r = soak::run(c, CoupledTank<double>(paper::coupled_tank<double>()), paper::rig<double>(delay, noise, 101),
                               soak::soak_schedule(1));
      const double flat = r.periods.back().max_w_norm / std::max(1e-12, r.periods[1].max_w_norm);
      s.worst_flat = std::max(s.worst_flat, flat);
      for (double rec : r.recovery_s) s.worst_recovery = std::max(s.worst_recovery, rec);
      s.max_w = std::max(s.max_w, r.max_w_norm);
      if (!r.finite) s.admissible = false;
    }
  s.iae_b1 /= n;
  s.iae_b2 /= n;
  if (s.worst_flat > 1.25 || s.worst_recovery > 60) s.admissible = false;
  return s;
}

void mean_std(const std::vector<double>& v, double& m, double& sd) {
  m = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  sd = 0;
  for (double x : v) sd += (x - m) * (x - m);
  sd = std::sqrt(sd / double(v.size() > 1 ? v.size() - 1 : 1));
}
}  // namespace

int main() {
  std::vector<Candidate> cands;
  for (double dz : {0.0, 0.005}) {
    cands.push_back({"projection only", 0, 0, dz, 10.0});
    for (double sigma : {1e-4, 3e-4, 1e-3}) cands.push_back({"sigma-mod", sigma, 0, dz, 10.0});
    for (double nu : {0.05, 0.2}) cands.push_back({"e-mod", 0, nu, dz, 10.0});
  }
  std::vector<Score> scores(cands.size());
  const unsigned threads = 2;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (std::size_t i = t; i < cands.size(); i += threads) scores[i] = evaluate(cands[i]);
    });
  for (auto& th : pool) th.join();

  std::printf("| leakage | sigma | nu | dead zone | w_max | B1 IAE | B2 IAE | max ||w|| | flat ratio | worst recovery [s] | admissible |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  int best = -1;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const auto& c = cands[i];
    const auto& s = scores[i];
    std::printf("| %s | %g | %g | %g | %g | %.1f | %.1f | %.2f | %.3f | %.1f | %s |\n", c.name.c_str(), c.sigma, c.nu, c.dead_zone,
                c.w_max, s.iae_b1, s.iae_b2, s.max_w, s.worst_flat, s.worst_recovery, s.admissible ? "yes" : "no");
    if (s.admissible && (best < 0 || s.iae_b1 + s.iae_b2 < scores[std::size_t(best)].iae_b1 + scores[std::size_t(best)].iae_b2))
      best = int(i);
  }
  if (best < 0) {
    std::printf("no admissible candidate\n");
    return 1;
  }
  const auto& b = cands[std::size_t(best)];
  std::printf("\nchosen: %s sigma = %g, nu = %g, dead_zone = %g, w_max = %g\n", b.name.c_str(), b.sigma, b.nu, b.dead_zone, b.w_max);
  const bool same = b.sigma == robust::kSigma && b.nu == robust::kNu && b.dead_zone == robust::kDeadZone && b.w_max == robust::kWMax;
  std::printf("presets/robust.hpp %s the choice (kSigma = %g, kNu = %g, kDeadZone = %g, kWMax = %g)\n",
              same ? "matches" : "DOES NOT match", robust::kSigma, robust::kNu, robust::kDeadZone, robust::kWMax);

  std::printf("\nheld-out: calibrated rig (%.2f s, %.2f cm), seeds 1-5, IAE on the measured level [cm s], mean +- std\n",
              paper::kCalibratedDelay_s, paper::kCalibratedNoiseStd_cm);
  std::printf("| preset | benchmark 1 | benchmark 2 |\n|---|---|---|\n");
  for (int which_preset = 0; which_preset < 2; ++which_preset) {
    const auto p = which_preset == 0 ? paper::nanfsmc<double>() : robust::nanfsmc<double>();
    std::vector<double> b1, b2;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      b1.push_back(bench_iae(p, 1, paper::kCalibratedDelay_s, paper::kCalibratedNoiseStd_cm, seed));
      b2.push_back(bench_iae(p, 2, paper::kCalibratedDelay_s, paper::kCalibratedNoiseStd_cm, seed));
    }
    double m1, s1, m2, s2;
    mean_std(b1, m1, s1);
    mean_std(b2, m2, s2);
    std::printf("| %s | %.1f +- %.1f | %.1f +- %.1f |\n", which_preset == 0 ? "paper (faithful)" : "robust", m1, s1, m2, s2);
  }
  return same ? 0 : 2;
}
