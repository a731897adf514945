#pragma once
// The QTS benchmark table as library functions (used by examples/mimo/03_quadruple_tank and by the
// Python module, so both print the same numbers):
//  - metrics of one run: per channel c, IAE, ISE, MAE, ITAE of y_d,c - y_c on the true levels and
//    the total variation of the pump that channel drives (pairing[c]);
//  - the table: settings P- (RGA pairing), P+ (RGA pairing) and P+ (diagonal pairing), for
//    NANFSMC, ANSMC, PID and NANFSMC+x, over noise seeds, mean +- std (n-1) per channel;
//  - its text: the linearization summary, the benchmark description and the Markdown table the
//    example prints, and a CSV of the same rows.
// Desktop code (threads, strings); the control step itself stays in core/.
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/plants/quadruple_tank_linearization.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/studies/paper_study.hpp"

namespace nanfsmc::qts {

/// Per-channel metrics of one QTS run (channel c = output y_c).
struct RunMetrics {
  std::array<ErrorIndices, kChannels> indices{};       ///< on the true levels
  std::array<double, kChannels> total_variation_command{};  ///< of the pump channel c drives [V]
  std::array<int, kChannels> pairing{};                 ///< pump (0-based) driven by channel c
};

/// Metrics of a 2-channel trace whose channel c drove pump pairing[c].
inline RunMetrics metrics(const Trace<double>& tr, const std::array<int, kChannels>& pairing) {
  RunMetrics m;
  m.pairing = pairing;
  for (int c = 0; c < kChannels; ++c) {
    m.indices[std::size_t(c)] =
        error_indices(tr.t_s, tr.channel(tr.reference, c, kChannels), tr.channel(tr.output_true, c, kChannels));
    m.total_variation_command[std::size_t(c)] = total_variation(tr.channel(tr.command, pairing[std::size_t(c)], tr.inputs));
  }
  return m;
}

/// One setting and pairing of the table.
struct TableCase {
  QtsSetting setting;
  QtsPairing pairing;
};
/// P- with the RGA pairing, P+ with the RGA pairing and, for comparison, P+ with the diagonal one.
inline std::vector<TableCase> table_cases() {
  return {{QtsSetting::minimum_phase, QtsPairing::rga},
          {QtsSetting::nonminimum_phase, QtsPairing::rga},
          {QtsSetting::nonminimum_phase, QtsPairing::diagonal}};
}
inline std::vector<QtsController> table_controllers() {
  return {QtsController::nanfsmc, QtsController::ansmc, QtsController::pid, QtsController::nanfsmc_cross};
}

/// One row of the table: one setting, pairing, controller and channel over the seeds.
struct TableRow {
  QtsSetting setting = QtsSetting::minimum_phase;
  QtsPairing pairing_choice = QtsPairing::rga;
  std::array<int, kChannels> pairing{};  ///< pump driven by each channel (resolved)
  QtsController controller = QtsController::nanfsmc;
  int channel = 0;                       ///< 0-based (y1 = 0)
  study::Spread IAE, MAE, ITAE, ISE, TV;
  std::vector<RunMetrics> runs;          ///< one per seed (both channels), in seed order
};

struct Table {
  std::vector<std::uint64_t> seeds;
  std::vector<TableRow> rows;  ///< case-major, then controller, then channel
};

/// Runs every case and controller of the table on the benchmark with each noise seed.
/// `threads` = 0 uses every core; the numbers do not depend on it.
inline Table table(const std::vector<std::uint64_t>& seeds, unsigned threads = 0) {
  const auto cases = table_cases();
  const auto ctrls = table_controllers();
  const auto sc = benchmark<double>();
  const std::size_t ns = seeds.size(), nc = ctrls.size();
  std::vector<RunMetrics> res(cases.size() * nc * ns);
  study::parallel_for(res.size(), [&](std::size_t j) {
    const auto& cs = cases[j / (nc * ns)];
    const QtsController ctrl = ctrls[(j / ns) % nc];
    const std::uint64_t seed = seeds[j % ns];
    const auto tr = run<double>(cs.setting, ctrl, sc, rig<double>(seed), cs.pairing);
    res[j] = metrics(tr, pairing(cs.setting, cs.pairing));
  }, threads);
  Table t;
  t.seeds = seeds;
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (std::size_t k = 0; k < nc; ++k)
      for (int c = 0; c < kChannels; ++c) {
        TableRow r;
        r.setting = cases[i].setting;
        r.pairing_choice = cases[i].pairing;
        r.pairing = pairing(cases[i].setting, cases[i].pairing);
        r.controller = ctrls[k];
        r.channel = c;
        std::vector<double> iae, mae, itae, ise, tv;
        for (std::size_t s = 0; s < ns; ++s) {
          const auto& m = res[(i * nc + k) * ns + s];
          const auto& e = m.indices[std::size_t(c)];
          iae.push_back(e.IAE);
          mae.push_back(e.MAE);
          itae.push_back(e.ITAE);
          ise.push_back(e.ISE);
          tv.push_back(m.total_variation_command[std::size_t(c)]);
          r.runs.push_back(m);
        }
        r.IAE = study::spread(iae);
        r.MAE = study::spread(mae);
        r.ITAE = study::spread(itae);
        r.ISE = study::spread(ise);
        r.TV = study::spread(tv);
        t.rows.push_back(std::move(r));
      }
  return t;
}

// ---- text ------------------------------------------------------------------------------------------

namespace detail {
template <typename... A>
std::string format(const char* fmt, A... a) {
  const int n = std::snprintf(nullptr, 0, fmt, a...);
  std::string s(std::size_t(n > 0 ? n : 0), '\0');
  std::snprintf(&s[0], s.size() + 1, fmt, a...);
  return s;
}
/// "1..5" for consecutive seeds from the first, else "1, 3, 7".
inline std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  bool consecutive = !seeds.empty();
  for (std::size_t i = 1; i < seeds.size(); ++i) consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  if (consecutive) return std::to_string(seeds.front()) + ".." + std::to_string(seeds.back());
  std::string s;
  for (auto x : seeds) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}
}  // namespace detail

/// "y1-v2, y2-v1"
inline std::string pairing_label(const std::array<int, kChannels>& p) {
  return detail::format("y1-v%d, y2-v%d", p[0] + 1, p[1] + 1);
}

/// Two lines: operating point, time constants, zeros, RGA and the pairing it suggests.
inline std::string linearization_summary(QtsSetting s) {
  const auto p = quadruple_tank_params<double>(s);
  const auto L = quadruple_tank_linearize<double>(p, quadruple_tank_v0<double>(s));
  const auto z = L.transmission_zeros();
  const auto rga = L.rga();
  return detail::format("%s: v0 = %.2f V, h0 = (%.2f, %.2f, %.2f, %.2f) cm, T = (%.1f, %.1f, %.1f, %.1f) s\n", to_string(s),
                        L.v0_V(0), L.h0_cm(0), L.h0_cm(1), L.h0_cm(2), L.h0_cm(3), L.T_s(0), L.T_s(1), L.T_s(2), L.T_s(3)) +
         detail::format("    zeros = %.5f, %.5f rad/s -> %s; RGA_11 = lambda = %.3f, RGA_12 = %.3f -> pairing %s\n",
                        z[0].real(), z[1].real(), L.minimum_phase() ? "minimum phase" : "NON-minimum phase", rga(0, 0),
                        rga(0, 1), rga(0, 0) >= 0.5 ? "y1-v1, y2-v2" : "y1-v2, y2-v1");
}

/// The benchmark, the rig and the seeds in two lines.
inline std::string benchmark_description(const std::vector<std::uint64_t>& seeds) {
  const auto sc = benchmark<double>();
  const auto r = rig<double>();
  return detail::format(
      "QTS benchmark: %.0f s, y_d1 10->13 (400 s)->9 (1200 s) cm, y_d2 11->14 (800 s) cm, +5 cm into tank 3 at 1500 s;\n"
      "rig Ts = %.2f s, delay %.1f s, noise %.2f cm, pumps [0, %.0f] V; %d seeds (%s); metrics on the true levels.\n",
      double(sc.duration_s), double(r.Ts_s), double(r.delay_s), double(r.noise_std), kPumpMax_V, int(seeds.size()),
      detail::seed_list(seeds).c_str());
}

/// The Markdown table (header and one line per row).
inline std::string table_markdown(const Table& t) {
  std::string s = "| setting | pairing | controller | ch | IAE [cm s] | MAE [cm] | ITAE [cm s^2] | TV(u) [V] |\n"
                  "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.rows)
    s += detail::format("| %s | %s | %s | y%d | %.1f ± %.1f | %.3f ± %.3f | %.3g ± %.2g | %.0f ± %.0f |\n", to_string(r.setting),
                        pairing_label(r.pairing).c_str(), to_string(r.controller), r.channel + 1, r.IAE.mean, r.IAE.std,
                        r.MAE.mean, r.MAE.std, r.ITAE.mean, r.ITAE.std, r.TV.mean, r.TV.std);
  return s;
}

/// What examples/mimo/03_quadruple_tank prints: both linearizations, the description, the table.
inline std::string report(const Table& t) {
  return linearization_summary(QtsSetting::minimum_phase) + linearization_summary(QtsSetting::nonminimum_phase) + "\n" +
         benchmark_description(t.seeds) + "\n" + table_markdown(t);
}

/// The rows as CSV, %.6g: setting, pairing (choice and pumps), controller, channel, seeds, then
/// mean and std of IAE [cm s], MAE [cm], ITAE [cm s^2], ISE [cm^2 s], TV(u) [V].
inline std::string table_csv(const Table& t) {
  std::string s = "setting,pairing,pump_y1,pump_y2,controller,channel,seeds,iae_mean,iae_std,mae_mean,mae_std,itae_mean,"
                  "itae_std,ise_mean,ise_std,tv_u_mean,tv_u_std\n";
  for (const auto& r : t.rows)
    s += detail::format("%s,%s,v%d,v%d,%s,y%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", to_string(r.setting),
                        to_string(r.pairing_choice), r.pairing[0] + 1, r.pairing[1] + 1, to_string(r.controller), r.channel + 1,
                        int(t.seeds.size()), r.IAE.mean, r.IAE.std, r.MAE.mean, r.MAE.std, r.ITAE.mean, r.ITAE.std, r.ISE.mean,
                        r.ISE.std, r.TV.mean, r.TV.std);
  return s;
}

}  // namespace nanfsmc::qts
