// SPDX-License-Identifier: BSD-3-Clause
// 06 - Run specs from a script: one spec per line on stdin, one JSON row per line on stdout, in
// input order (the study engine's run_batch on every core). A line is whitespace-separated
// key=value pairs: plant=, controller=, scenario= name the kinds (defaults: coupled_tank, nanfsmc,
// benchmark1); every other key is a spec parameter (rig.delay_s=1.75, controller.Q_inv=0.02,
// plant.C1=0.5, ...), a number when it parses as one, else a word. Blank lines and lines starting
// with '#' are skipped. A row is {"error": "", "iae": ..., ...} with the metric names of
// studies/spec.hpp (NaN as null); a bad spec gives a row whose "error" names the parameter.
// This is what python/nanfsmc/tuning.py's subprocess evaluator talks to.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "nanfsmc/studies/engine.hpp"

namespace {
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}
}  // namespace

int main(int argc, char** argv) {
  namespace st = nanfsmc::studies;
  CLI::App app{"Run study specs (key=value lines on stdin) and print one JSON row per spec."};
  unsigned threads = 0;
  app.add_option("--threads", threads, "worker threads (0: every core)")->check(CLI::Range(0u, 1024u));
  CLI11_PARSE(app, argc, argv);

  std::vector<st::RunSpec> specs;
  std::vector<std::string> parse_errors;
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#') continue;
    std::istringstream in(line);
    st::RunSpec s;
    std::string tok, err;
    while (in >> tok) {
      const auto eq = tok.find('=');
      if (eq == std::string::npos || eq == 0) {
        err = "malformed token '" + tok + "' (expected key=value)";
        break;
      }
      const std::string k = tok.substr(0, eq), v = tok.substr(eq + 1);
      if (k == "plant") s.plant = v;
      else if (k == "controller") s.controller = v;
      else if (k == "scenario") s.scenario = v;
      else {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (!v.empty() && end && *end == '\0') s.set(k, x);
        else s.set(k, v);
      }
    }
    specs.push_back(std::move(s));
    parse_errors.push_back(err);
  }
  st::BatchOptions o;
  o.threads = threads;
  const auto rows = st::run_batch(specs, o);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string error = parse_errors[i].empty() ? rows[i].error : parse_errors[i];
    std::string out = "{\"error\": " + json_string(error);
    if (error.empty())
      for (const auto& [k, v] : rows[i].metrics()) {
        char b[40];
        if (std::isfinite(v)) std::snprintf(b, sizeof b, "%.17g", v);
        else std::snprintf(b, sizeof b, "null");
        out += ", " + json_string(k) + ": " + b;
      }
    std::fputs((out + "}\n").c_str(), stdout);
  }
  return 0;
}
