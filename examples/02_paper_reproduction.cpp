// 02 - The paper reproduction (README main job).
//  1. Calibrates the rig's transport delay and sensor noise on Table III (PID cases 1-7) alone.
//  2. Runs NANFSMC, ANSMC and PID case 1 on benchmarks 1 and 2 of the calibrated rig over seeds.
//  3. Prints Tables III, IV, V side by side with the paper's, the improvement percentages and
//     the transients of Figs. 11-12; writes tables (Markdown, CSV) and traces (CSV) to --out.
// NANFSMC and ANSMC are predictions here: nothing of theirs is fitted.
//
// usage: 02_paper_reproduction [--out DIR] [--seeds N] [--quick] [--threads N]
#include <nanfsmc/nanfsmc.hpp>
#include <nanfsmc/studies/paper_study.hpp>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>

using namespace nanfsmc;

namespace {

struct Out {
  std::FILE* md = nullptr;
  void both(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
};
void Out::both(const char* fmt, ...) {
  va_list a;
  va_start(a, fmt);
  std::vprintf(fmt, a);
  va_end(a);
  if (md) {
    va_start(a, fmt);
    std::vfprintf(md, fmt, a);
    va_end(a);
  }
}

std::string pm(const study::Spread& s, const char* fmt) {
  char a[64], b[64];
  std::snprintf(a, sizeof a, fmt, s.mean);
  std::snprintf(b, sizeof b, fmt, s.std);
  return std::string(a) + " ± " + b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out";
  int n_seeds = 5;
  bool quick = false;
  unsigned threads = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) n_seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = unsigned(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--quick")) quick = true;
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--seeds N] [--quick] [--threads N]\n", argv[0]);
      return 2;
    }
  }
  if (n_seeds < 1) { std::fprintf(stderr, "--seeds must be >= 1 (got %d)\n", n_seeds); return 2; }
  mkdir(out_dir.c_str(), 0755);
  const std::string trace_dir = out_dir + "/traces";
  mkdir(trace_dir.c_str(), 0755);
  Out o;
  o.md = std::fopen((out_dir + "/tables.md").c_str(), "w");

  // ---- 1. calibration on Table III -----------------------------------------------------------
  auto grid = study::CalibrationGrid::standard();
  if (quick) grid = study::CalibrationGrid::quick();
  std::fprintf(stderr, "calibrating on Table III: %zu delays x %zu noise levels x 7 PID cases x %zu seeds\n",
               grid.delay_s.size(), grid.noise_std.size(), grid.seeds.size());
  const auto cal = study::calibrate(grid, threads);
  const auto& b = cal.best;
  o.both("# NANFSMC paper reproduction\n\n");
  o.both("## Rig calibration on Table III (PID cases only)\n\n");
  o.both("Grid: delay %g..%g s (%zu values), noise sigma %g..%g cm (%zu values), seeds %zu; objective = mean over the 7 "
         "cases of ln(MAE_ours/MAE_paper)^2 on benchmark 1.\n\n",
         grid.delay_s.front(), grid.delay_s.back(), grid.delay_s.size(), grid.noise_std.front(),
         grid.noise_std.back(), grid.noise_std.size(), grid.seeds.size());
  o.both("**Calibrated rig: transport delay = %.2f s, sensor noise sigma = %.2f cm** (objective %.4f; C1 = C2 = 0.55, Ts = 0.01 s)\n\n",
         b.delay_s, b.noise_std, b.objective);
  o.both("### Table III: PID cases (benchmark 1)\n\n");
  o.both("| case | kp | ki | kd | MAE ours [cm] | MAE paper | IAE ours [cm s] | IAE paper | IAE ratio to case 1, ours | paper |\n");
  o.both("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 7; ++k) {
    const auto& g = paper::kPidCases[k];
    o.both("| %d | %g | %g | %g | %.3f | %.3f | %.1f | %.3f | %.3f | %.3f |\n", k + 1, g[0], g[1], g[2], b.mae[k],
           paper::kTable3[k].MAE, b.iae[k], paper::kTable3[k].IAE, b.iae[k] / b.iae[0],
           paper::kTable3[k].IAE / paper::kTable3[0].IAE);
  }
  if (std::FILE* f = std::fopen((out_dir + "/calibration.csv").c_str(), "w")) {
    std::fprintf(f, "delay_s,noise_std,objective");
    for (int k = 1; k <= 7; ++k) std::fprintf(f, ",mae_case%d_cm", k);
    std::fprintf(f, "\n");
    for (const auto& p : cal.points) {
      std::fprintf(f, "%g,%g,%.6g", p.delay_s, p.noise_std, p.objective);
      for (double m : p.mae) std::fprintf(f, ",%.6g", m);
      std::fprintf(f, "\n");
    }
    std::fclose(f);
  }

  // ---- 2. predictions on the calibrated rig ----------------------------------------------------
  std::vector<std::uint64_t> seeds;
  for (int s = 1; s <= n_seeds; ++s) seeds.push_back(std::uint64_t(s));
  study::RunOptions opts;
  opts.keep_trace = true;
  const auto rig = paper::rig<double>(b.delay_s, b.noise_std, 1);
  std::fprintf(stderr, "running benchmarks 1 and 2 for NANFSMC, ANSMC, PID over %d seeds\n", n_seeds);
  const auto runs = study::reproduce(rig, seeds, opts, threads);

  std::FILE* csv = std::fopen((out_dir + "/tables.csv").c_str(), "w");
  if (csv) std::fprintf(csv, "table,benchmark,controller,index,ours_mean,ours_std,ours_min,ours_max,paper\n");
  for (int bench = 1; bench <= 2; ++bench) {
    const auto& pub = bench == 1 ? paper::kTable4 : paper::kTable5;
    o.both("\n## Table %s: benchmark %d%s (%d seeds, mean ± std; indices on the measured level)\n\n", bench == 1 ? "IV" : "V",
           bench, bench == 2 ? " with disturbances at 300 s and 500 s" : "", n_seeds);
    o.both("| index | NANFSMC ours | NANFSMC paper | ANSMC ours | ANSMC paper | PID ours | PID paper |\n|---|---|---|---|---|---|---|\n");
    const auto* r = &runs[std::size_t(bench - 1) * 3];
    o.both("| IAE [cm s] | %s | %.4f | %s | %.4f | %s | %.4f |\n", pm(r[0].IAE, "%.1f").c_str(), pub[0].IAE,
           pm(r[1].IAE, "%.1f").c_str(), pub[1].IAE, pm(r[2].IAE, "%.1f").c_str(), pub[2].IAE);
    o.both("| MAE [cm] | %s | %.4f | %s | %.4f | %s | %.4f |\n", pm(r[0].MAE, "%.4f").c_str(), pub[0].MAE,
           pm(r[1].MAE, "%.4f").c_str(), pub[1].MAE, pm(r[2].MAE, "%.4f").c_str(), pub[2].MAE);
    o.both("| ITAE [cm s²] | %s | %.4g | %s | %.4g | %s | %.4g |\n", pm(r[0].ITAE, "%.4g").c_str(), pub[0].ITAE,
           pm(r[1].ITAE, "%.4g").c_str(), pub[1].ITAE, pm(r[2].ITAE, "%.4g").c_str(), pub[2].ITAE);
    o.both("| ISE [cm² s] | %s | - | %s | - | %s | - |\n", pm(r[0].ISE, "%.1f").c_str(), pm(r[1].ISE, "%.1f").c_str(),
           pm(r[2].ISE, "%.1f").c_str());
    o.both("| TV(u) [V] | %s | - | %s | - | %s | - |\n", pm(r[0].TV, "%.0f").c_str(), pm(r[1].TV, "%.0f").c_str(),
           pm(r[2].TV, "%.0f").c_str());
    o.both("\nImprovement of NANFSMC (100 (other - NANFSMC) / other, on the means):\n\n");
    o.both("| index | vs ANSMC ours | vs ANSMC paper | vs PID ours | vs PID paper |\n|---|---|---|---|---|\n");
    const double ours[3][3] = {{r[0].IAE.mean, r[0].MAE.mean, r[0].ITAE.mean}, {r[1].IAE.mean, r[1].MAE.mean, r[1].ITAE.mean},
                               {r[2].IAE.mean, r[2].MAE.mean, r[2].ITAE.mean}};
    const double theirs[3][3] = {{pub[0].IAE, pub[0].MAE, pub[0].ITAE}, {pub[1].IAE, pub[1].MAE, pub[1].ITAE},
                                 {pub[2].IAE, pub[2].MAE, pub[2].ITAE}};
    const char* names[3] = {"IAE", "MAE", "ITAE"};
    for (int i = 0; i < 3; ++i)
      o.both("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", names[i], study::improvement_pct(ours[0][i], ours[1][i]),
             study::improvement_pct(theirs[0][i], theirs[1][i]), study::improvement_pct(ours[0][i], ours[2][i]),
             study::improvement_pct(theirs[0][i], theirs[2][i]));
    int wins = 0;
    for (int s = 0; s < n_seeds; ++s) wins += r[0].runs[s].indices.IAE < r[1].runs[s].indices.IAE;
    o.both("\nNANFSMC IAE below ANSMC's on %d of %d seeds.\n", wins, n_seeds);
    if (csv)
      for (int c = 0; c < 3; ++c) {
        const study::Spread* sp[3] = {&r[c].IAE, &r[c].MAE, &r[c].ITAE};
        for (int i = 0; i < 3; ++i)
          std::fprintf(csv, "%s,%d,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g\n", bench == 1 ? "IV" : "V", bench,
                       study::name(r[c].controller), names[i], sp[i]->mean, sp[i]->std, sp[i]->min, sp[i]->max, theirs[c][i]);
      }

    // transients (seed 1, true level)
    o.both("\n### Transients, benchmark %d (seed 1, true level; band ±%.1f cm)\n\n", bench, opts.settling_band);
    o.both("| event t [s] | target [cm] | controller | peak ours [cm] | peak paper | trough ours [cm] | trough paper | settling ours [s] | settling paper |\n");
    o.both("|---|---|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < 3; ++c)
      for (const auto& t : r[c].runs[0].transients) {
        const paper::PublishedTransient* pt = nullptr;
        for (const auto& p : paper::kTransients)
          if (p.benchmark == bench && p.t_event_s == t.t_event_s && p.controller == c) pt = &p;
        char pk[32] = "-", tg[32] = "-", st[32] = "-";
        if (pt) {
          std::snprintf(pk, sizeof pk, "%.1f", pt->peak);
          std::snprintf(tg, sizeof tg, "%.1f", pt->trough);
          std::snprintf(st, sizeof st, "%s%.0f", pt->at_least ? ">" : "", pt->settling_s);
        }
        char sv[32];
        if (std::isnan(t.settling_s)) std::snprintf(sv, sizeof sv, "not settled");
        else std::snprintf(sv, sizeof sv, "%.1f", t.settling_s);
        o.both("| %.0f | %.0f | %s | %.2f | %s | %.2f | %s | %s | %s |\n", t.t_event_s, t.target,
               study::name(r[c].controller), t.peak, pk, t.trough, tg, sv, st);
      }
    for (int c = 0; c < 3; ++c) {
      char fn[256];
      std::snprintf(fn, sizeof fn, "%s/benchmark%d_%s.csv", trace_dir.c_str(), bench, study::name(r[c].controller));
      if (!write_trace_csv(r[c].runs[0].trace, fn)) std::fprintf(stderr, "cannot write %s\n", fn);
    }
  }
  if (csv) std::fclose(csv);

  // ---- 3. sensitivity: the same predictions at the next-best calibration points ---------------
  const auto valley = study::best_points(cal, 5);
  o.both("\n## Sensitivity to the calibration (the 5 best grid points, seeds 1-2, IAE mean)\n\n");
  o.both("| delay [s] | noise sigma [cm] | objective | B1 NANFSMC | B1 ANSMC | B1 PID | B2 NANFSMC | B2 ANSMC | B2 PID |\n");
  o.both("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& p : valley) {
    const auto rr = study::reproduce(paper::rig<double>(p.delay_s, p.noise_std, 1), {1, 2}, {}, threads);
    o.both("| %.2f | %.2f | %.4f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", p.delay_s, p.noise_std, p.objective,
           rr[0].IAE.mean, rr[1].IAE.mean, rr[2].IAE.mean, rr[3].IAE.mean, rr[4].IAE.mean, rr[5].IAE.mean);
  }

  // ---- 4. options beyond the paper, next to the faithful NANFSMC ------------------------------
  o.both("\n## NANFSMC options beyond the paper (calibrated rig, seeds 1-%d, means)\n\n", n_seeds);
  o.both("| variant | B1 IAE | B1 TV(u) [V] | B2 IAE | B2 TV(u) [V] |\n|---|---|---|---|---|\n");
  for (const auto& v : study::compare_variants(study::nanfsmc_option_variants(), rig, seeds, threads))
    o.both("| %s | %.1f | %.0f | %.1f | %.0f |\n", v.name.c_str(), v.IAE[0], v.TV[0], v.IAE[1], v.TV[1]);
  if (o.md) std::fclose(o.md);
  std::printf("\nwrote %s/tables.md, tables.csv, calibration.csv, traces/*.csv\n", out_dir.c_str());
  return 0;
}
