// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The quadruple-tank (QTS) benchmark table on the study engine, computed and rendered once (the
// C++ example 03 and Python's `nanfsmc qts` call it):
//  - settings P- (RGA pairing), P+ (RGA pairing) and P+ (diagonal pairing), for NANFSMC, ANSMC,
//    decentralized PID and NANFSMC+x (each channel also sees the other channel's error);
//  - per channel c: IAE, ISE, MAE, ITAE of y_d,c - y_c on the true levels, and the total variation
//    of the pump that channel drives (pairing[c]), over noise seeds, mean +- std (n - 1);
//  - its text: both linearizations, the benchmark and the Markdown table; and a CSV of the rows.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/studies/engine.hpp"
#include "nanfsmc/studies/paper.hpp"

namespace nanfsmc::studies::qts_study {

constexpr int kChannels = qts::kChannels;

struct Case {
  QtsSetting setting;
  QtsPairing pairing;
};
std::vector<Case> table_cases();
std::vector<QtsController> table_controllers();

/// The spec of one QTS run.
RunSpec spec(QtsSetting setting, QtsController controller, std::uint64_t seed, QtsPairing pairing = QtsPairing::rga);

struct TableRow {
  QtsSetting setting = QtsSetting::minimum_phase;
  QtsPairing pairing_choice = QtsPairing::rga;
  std::array<int, kChannels> pairing{};  ///< pump driven by each channel (resolved)
  QtsController controller = QtsController::nanfsmc;
  int channel = 0;  ///< 0-based (y1 = 0)
  Spread IAE, MAE, ITAE, ISE, TV;
};

struct Table {
  std::vector<std::uint64_t> seeds;
  std::vector<TableRow> rows;  ///< case-major, then controller, then channel
};

Table table(const std::vector<std::uint64_t>& seeds, const BatchOptions& options = {});

std::string pairing_label(const std::array<int, kChannels>& p);
std::string linearization_summary(QtsSetting s);
std::string benchmark_description(const std::vector<std::uint64_t>& seeds);
std::string table_markdown(const Table& t);
/// Both linearizations, the description, the table (what example 03 prints).
std::string report(const Table& t);
std::string table_csv(const Table& t);

}  // namespace nanfsmc::studies::qts_study
