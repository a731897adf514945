// SPDX-License-Identifier: BSD-3-Clause
// Soak benchmark: hours of simulated time at 100 Hz on the calibrated rig (tests/sim/soak_loop.hpp
// has the schedule: periodic reference changes, an unreachable-reference hour, a stuck-sensor
// minute), faithful paper preset vs robust preset. Writes one CSV row per period and preset:
//   preset,t0_h,max_w_norm,std_u,share_at_limit,iae,faults
// and prints the recoveries. Usage: soak [hours=24] [csv=soak.csv] [seed=1]
// `soak spike` instead measures one sensor spike (1e6 and 1e300 cm at t = 1000 s, 15 cm held for
// 3000 s, seed 1): the largest change of the true level against the spike-free run, per preset.
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include "nanfsmc/presets/robust.hpp"
#include "soak_loop.hpp"

using namespace nanfsmc;

namespace {
int spike_report() {
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  const auto rig = paper::calibrated_rig<double>(1);
  for (int robust_preset = 0; robust_preset < 2; ++robust_preset)
    for (double spike : {1e6, 1e300}) {
      soak::Schedule s;
      s.duration_s = 3000;
      s.period_s = 3000;
      s.reference = {{0.0, 15.0}};
      const auto params = robust_preset ? robust::nanfsmc<double>() : paper::nanfsmc<double>();
      std::vector<double> y0, y1;
      paper::NanfsmcController<double> c0(params), c1(params);
      soak::run(c0, plant, rig, s, &y0);
      s.spikes = {{1000.0, spike}};
      soak::run(c1, plant, rig, s, &y1);
      double up = 0, down = 0, last_off = 0;
      for (std::size_t k = 100000; k < y1.size(); ++k) {
        const double d = y1[k] - y0[k];
        up = std::max(up, d);
        down = std::min(down, d);
        if (std::fabs(d) > 0.5) last_off = double(k - 100000) * rig.Ts_s;
      }
      std::printf("%-8s spike %g cm: true level up to %+.2f / %+.2f cm off the spike-free run, more than 0.5 cm off until %.0f s after\n",
                  robust_preset ? "robust" : "faithful", spike, up, down, last_off);
    }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "spike") return spike_report();
  const int hours = argc > 1 ? std::atoi(argv[1]) : 24;
  const std::string csv = argc > 2 ? argv[2] : "soak.csv";
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  if (hours < 1) { std::fprintf(stderr, "soak: hours must be >= 1\n"); return 1; }
  const auto sched = soak::soak_schedule(hours);
  const auto rig = paper::calibrated_rig<double>(seed);
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  soak::Result res[2];
  std::thread th([&] {
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    res[0] = soak::run(c, plant, rig, sched);
  });
  {
    paper::NanfsmcController<double> c(robust::nanfsmc<double>());
    res[1] = soak::run(c, plant, rig, sched);
  }
  th.join();
  const char* names[2] = {"faithful", "robust"};
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) { std::perror(csv.c_str()); return 1; }
  std::fprintf(f, "preset,t0_h,max_w_norm,std_u,share_at_limit,iae,faults\n");
  for (int i = 0; i < 2; ++i)
    for (const auto& p : res[i].periods)
      std::fprintf(f, "%s,%.4f,%.6g,%.6g,%.6g,%.6g,%ld\n", names[i], p.t0_s / 3600.0, p.max_w_norm, p.std_u, p.share_at_limit, p.iae,
                   p.faults);
  std::fclose(f);
  std::printf("soak: %d h at %.0f Hz (%ld samples), calibrated rig, seed %llu -> %s\n", hours, 1.0 / rig.Ts_s,
              long(std::llround(sched.duration_s / rig.Ts_s)), static_cast<unsigned long long>(seed), csv.c_str());
  for (int i = 0; i < 2; ++i) {
    std::printf("%-9s max ||w|| %.2f, IAE %.0f cm s, recovery after the unreachable reference %.1f s, after the stuck sensor %.1f s, "
                "commands finite: %s\n",
                names[i], res[i].max_w_norm, res[i].iae, res[i].recovery_s[0], res[i].recovery_s[1], res[i].finite ? "yes" : "no");
  }
  return 0;
}
