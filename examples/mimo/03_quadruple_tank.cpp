// 03: NANFSMC, ANSMC and decentralized PID on Johansson's quadruple tank, settings P- and P+.
// Prints the linearization of each setting (time constants, zeros, RGA) and the benchmark table:
// per setting, controller and channel, mean +- std over noise seeds of IAE [cm s], MAE [cm],
// ITAE [cm s^2] on the true levels, and the total variation of the channel's pump command [V].
// P+ is run with the RGA pairing (y1 <- v2, y2 <- v1) and, for comparison, the diagonal pairing.
// NANFSMC+x: NANFSMC whose RBF networks also take the other channel's normalized error.
// The table is computed and formatted by studies/qts_study.hpp, which the Python module calls too
// (`python -m nanfsmc qts` writes the same text).
//   usage: 03_quadruple_tank [seeds = 5]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "nanfsmc/studies/qts_study.hpp"

using namespace nanfsmc;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  if (seeds < 1) { std::fprintf(stderr, "seeds must be >= 1\n"); return 1; }
  std::vector<std::uint64_t> s;
  for (int k = 1; k <= seeds; ++k) s.push_back(std::uint64_t(k));
  std::fputs(qts::report(qts::table(s)).c_str(), stdout);
  return 0;
}
