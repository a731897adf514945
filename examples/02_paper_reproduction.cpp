// SPDX-License-Identifier: BSD-3-Clause
// 02 - The paper reproduction (the README's main job), a thin front-end on the study layer:
//  1. calibrates the rig's transport delay and sensor noise on Table III (PID cases 1-7) alone;
//  2. runs NANFSMC, ANSMC and PID case 1 on benchmarks 1 and 2 of the calibrated rig over seeds;
//  3. prints Tables III, IV, V side by side with the paper's, the improvements, the transients,
//     the sensitivity to the calibration and the options beyond the paper, and writes the tables
//     (Markdown, CSV) and traces (CSV) to --out.
// NANFSMC and ANSMC are predictions here: nothing of theirs is fitted. The study and its text are
// nanfsmc::studies::run_paper_study / write_paper_study, which `python -m nanfsmc paper` calls too.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include "nanfsmc/studies/io.hpp"
#include "nanfsmc/studies/paper.hpp"

int main(int argc, char** argv) {
  namespace st = nanfsmc::studies;
  CLI::App app{"The NANFSMC paper reproduction: calibration on Table III, Tables IV and V, written to --out."};
  std::string out_dir = "out";
  int seeds = 5;
  unsigned threads = 0;
  bool quick = false;
  app.add_option("--out", out_dir, "output directory (created if missing)");
  // integer first, then range: "--seeds abc" says it is not an integer, "--threads -1" that it is out of range
  app.add_option("--seeds", seeds, "noise seeds 1..N for Tables IV and V")
      ->check(CLI::TypeValidator<int>("an integer"))
      ->check(CLI::Range(1, 1000));
  app.add_option("--threads", threads, "worker threads (0: every core)")
      ->check(CLI::TypeValidator<long>("an integer"))
      ->check(CLI::Range(0L, 1024L));
  app.add_flag("--quick", quick, "coarse calibration grid (4 delays x 3 noise levels, 1 seed)");
  CLI11_PARSE(app, argc, argv);

  st::PaperStudyOptions o;
  o.quick = quick;
  o.seeds = seeds;
  o.batch.threads = threads;
  std::atomic<std::size_t> last_pct{0};
  o.progress = [&](std::size_t done, std::size_t total) {
    const std::size_t pct = 100 * done / total;
    if (pct >= last_pct + 10 || done == total) {
      last_pct = pct;
      std::fprintf(stderr, "\r%zu of %zu runs", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    }
  };
  try {
    st::make_directories(out_dir);  // fail before the work, not after it
    const auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "paper study: %zu closed-loop runs\n", st::paper_study_runs(o));
    const auto study = st::run_paper_study(o);
    const auto written = st::write_paper_study(study, out_dir);
    std::fputs(st::tables_markdown(study).c_str(), stdout);
    std::printf("\nwrote %zu files to %s/ in %.1f s\n", written.size(), out_dir.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "02_paper_reproduction: %s\n", e.what());
    return 1;
  }
  return 0;
}
