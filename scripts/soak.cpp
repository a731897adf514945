// Soak benchmark: hours of simulated time at 100 Hz on the calibrated rig (tests/sim/soak_loop.hpp
// has the schedule: periodic reference changes, an unreachable-reference hour, a stuck-sensor
// minute), faithful paper preset vs robust preset. Writes one CSV row per period and preset:
//   preset,t0_h,max_w_norm,std_u,share_at_limit,iae,faults
// and prints the recoveries. Usage: soak [hours=24] [csv=soak.csv] [seed=1]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "nanfsmc/presets/robust.hpp"
#include "soak_loop.hpp"

using namespace nanfsmc;

int main(int argc, char** argv) {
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
