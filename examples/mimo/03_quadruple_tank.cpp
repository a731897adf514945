// 03: NANFSMC, ANSMC and decentralized PID on Johansson's quadruple tank, settings P- and P+.
// Prints the linearization of each setting (time constants, zeros, RGA) and the benchmark table:
// per setting, controller and channel, mean +- std over noise seeds of IAE [cm s], MAE [cm],
// ITAE [cm s^2] on the true levels, and the total variation of the channel's pump command [V].
// P+ is run with the RGA pairing (y1 <- v2, y2 <- v1) and, for comparison, the diagonal pairing.
// NANFSMC+x: NANFSMC whose RBF networks also take the other channel's normalized error.
//   usage: 03_quadruple_tank [seeds = 5]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/plants/quadruple_tank_linearization.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"

using namespace nanfsmc;

namespace {
struct Stat {
  std::vector<double> v;
  double mean() const { double s = 0; for (double x : v) s += x; return v.empty() ? 0 : s / double(v.size()); }
  double std() const {
    if (v.size() < 2) return 0;
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size() - 1));
  }
};

void print_linearization(QtsSetting s) {
  const auto p = quadruple_tank_params<double>(s);
  const auto L = quadruple_tank_linearize<double>(p, quadruple_tank_v0<double>(s));
  const auto z = L.transmission_zeros();
  const auto rga = L.rga();
  std::printf("%s: v0 = %.2f V, h0 = (%.2f, %.2f, %.2f, %.2f) cm, T = (%.1f, %.1f, %.1f, %.1f) s\n", to_string(s),
              L.v0_V(0), L.h0_cm(0), L.h0_cm(1), L.h0_cm(2), L.h0_cm(3), L.T_s(0), L.T_s(1), L.T_s(2), L.T_s(3));
  std::printf("    zeros = %.5f, %.5f rad/s -> %s; RGA_11 = lambda = %.3f, RGA_12 = %.3f -> pairing %s\n", z[0].real(),
              z[1].real(), L.minimum_phase() ? "minimum phase" : "NON-minimum phase", rga(0, 0), rga(0, 1),
              rga(0, 0) >= 0.5 ? "y1-v1, y2-v2" : "y1-v2, y2-v1");
}
}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  if (seeds < 1) { std::fprintf(stderr, "seeds must be >= 1\n"); return 1; }
  print_linearization(QtsSetting::minimum_phase);
  print_linearization(QtsSetting::nonminimum_phase);
  const auto sc = qts::benchmark<double>();
  std::printf("\nQTS benchmark: %.0f s, y_d1 10->13 (400 s)->9 (1200 s) cm, y_d2 11->14 (800 s) cm, +5 cm into tank 3 at 1500 s;\n"
              "rig Ts = %.2f s, delay %.1f s, noise %.2f cm, pumps [0, %.0f] V; %d seeds (1..%d); metrics on the true levels.\n\n",
              double(sc.duration_s), double(qts::rig<double>().Ts_s), double(qts::rig<double>().delay_s),
              double(qts::rig<double>().noise_std_cm), qts::kPumpMax_V, seeds, seeds);
  std::printf("| setting | pairing | controller | ch | IAE [cm s] | MAE [cm] | ITAE [cm s^2] | TV(u) [V] |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  struct Case { QtsSetting s; QtsPairing p; };
  const Case cases[] = {{QtsSetting::minimum_phase, QtsPairing::rga},
                        {QtsSetting::nonminimum_phase, QtsPairing::rga},
                        {QtsSetting::nonminimum_phase, QtsPairing::diagonal}};
  for (const auto& cs : cases) {
    const auto pr = qts::pairing(cs.s, cs.p);
    for (auto ctrl : {QtsController::nanfsmc, QtsController::ansmc, QtsController::pid, QtsController::nanfsmc_cross}) {
      Stat iae[2], mae[2], itae[2], tv[2];
      for (int seed = 1; seed <= seeds; ++seed) {
        const auto tr = qts::run<double>(cs.s, ctrl, sc, qts::rig<double>(std::uint64_t(seed)), cs.p);
        for (int c = 0; c < 2; ++c) {
          const auto m = error_indices(tr.t_s, tr.channel(tr.reference_cm, c, 2), tr.channel(tr.level_true_cm, c, 2));
          iae[c].v.push_back(m.IAE);
          mae[c].v.push_back(m.MAE);
          itae[c].v.push_back(m.ITAE);
          tv[c].v.push_back(total_variation(tr.channel(tr.u_V, pr[std::size_t(c)], 2)));
        }
      }
      for (int c = 0; c < 2; ++c)
        std::printf("| %s | y1-v%d, y2-v%d | %s | y%d | %.1f ± %.1f | %.3f ± %.3f | %.3g ± %.2g | %.0f ± %.0f |\n", to_string(cs.s),
                    pr[0] + 1, pr[1] + 1, to_string(ctrl), c + 1, iae[c].mean(), iae[c].std(), mae[c].mean(), mae[c].std(),
                    itae[c].mean(), itae[c].std(), tv[c].mean(), tv[c].std());
    }
  }
  return 0;
}
