// SPDX-License-Identifier: BSD-3-Clause
// 05 - The verdict study, a thin front-end on nanfsmc::studies::run_verdict_study:
//  1. calibrates the rig's delay x white noise on the PID evidence alone under each reading of the
//     paper's indices (MAE in cm, IAE in cm s, scale-free transients and IAE ratios), with each
//     reading's region (every point within the seed noise of the best);
//  2. adds the rig effects (coloured noise, sensor low-pass, quantization, pump lag and dead zone,
//     flow- and level-dependent noise) to the calibration one at a time;
//  3. maps NANFSMC against ANSMC and PID over delay x noise and over C1, C2, Kp;
//  4. judges each of the paper's claims on every plausible rig;
// prints the calibration regions, the effects and the claims (verdict.md), and writes the CSVs
// that python/nanfsmc/verdict_plots.py draws. No controller parameter is fitted to anything.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include "nanfsmc/studies/io.hpp"
#include "nanfsmc/studies/verdict.hpp"

int main(int argc, char** argv) {
  namespace st = nanfsmc::studies;
  CLI::App app{"The verdict study: calibration regions per reading, rig effects, verdict maps and the claims, written to --out."};
  std::string out_dir = "out/verdict";
  unsigned threads = 0;
  bool quick = false;
  app.add_option("--out", out_dir, "output directory (created if missing)");
  app.add_option("--threads", threads, "worker threads (0: every core)")->check(CLI::Range(0u, 1024u));
  app.add_flag("--quick", quick, "tiny grids (a smoke run, minutes become seconds)");
  CLI11_PARSE(app, argc, argv);

  st::VerdictOptions o;
  o.quick = quick;
  o.batch.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  o.progress = [&](const std::string& stage, std::size_t done, std::size_t total) {
    std::fprintf(stderr, "[%zu/%zu] %s (%.0f s)\n", done, total, stage.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  try {
    st::make_directories(out_dir);
    const auto study = st::run_verdict_study(o);
    const auto written = st::write_verdict_study(study, out_dir);
    std::fputs(st::verdict_markdown(study).c_str(), stdout);
    std::printf("\nwrote %zu files to %s/ in %.1f s\n", written.size(), out_dir.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "05_verdict: %s\n", e.what());
    return 1;
  }
  return 0;
}
