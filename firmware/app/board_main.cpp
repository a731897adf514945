// SPDX-License-Identifier: BSD-3-Clause
// The control task as it runs on a board: SysTick interrupts every 10 ms and its handler calls
// ControlTask::tick(), which reads the measurement source, steps the controller and writes the
// command sink. Here the two are stand-ins for the drivers a board provides (an ADC reading the
// level sensor, a DAC or PWM driving the pump): a first-order model of the tank in place of the
// ADC, a variable in place of the DAC. Replace Sensor and Pump by the board's drivers.
//
// Under QEMU (mps2-an386; scripts/pil_firmware.sh builds it as board_app.elf, the ctest test
// pil_board runs it with -icount shift=4,sleep=off) it runs kTicks ticks and exits with 0 when
// every command was finite and within [0, 12] V and the level came near the reference.
#include <cmath>
#include <cstdint>

#include "../semihosting.hpp"
#include "control_task.hpp"

namespace {

constexpr int kTicks = 3000;  // 30 s: past the 11 s start-up
volatile std::uint32_t& syst_csr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u); }
volatile std::uint32_t& syst_rvr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u); }
volatile std::uint32_t& syst_cvr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u); }
constexpr std::uint32_t kSysTickPeriod = 250000;  // 10 ms at 25 MHz

float g_pump_V = 0;    // the "DAC"
float g_level_cm = 0;  // what the "ADC" reads

class Sensor final : public nanfsmc::app::MeasurementSource {  // stand-in: an ADC driver
 public:
  bool read(nanfsmc::app::Sample& s) override {
    g_level_cm += 0.01f * (0.3f * g_pump_V - 0.05f * g_level_cm);  // a first-order stand-in for the tank
    s = {10.0f, g_level_cm};
    return true;
  }
};
class Pump final : public nanfsmc::app::CommandSink {  // stand-in: a DAC / PWM driver
 public:
  void write(float command, nanfsmc::Status) override {
    if (!(command >= 0.0f && command <= 12.0f)) bad = true;
    g_pump_V = command;
  }
  bool bad = false;
};
struct SysTickCounter {
  nanfsmc::app::CounterReading operator()() const { return {syst_cvr(), kSysTickPeriod}; }
};

Sensor sensor;
Pump pump;
nanfsmc::app::ControlTask<SysTickCounter> task{sensor, pump, SysTickCounter{}};
volatile int g_ticks = 0;

}  // namespace

extern "C" void board_systick_handler() {  // the 100 Hz control interrupt
  if (g_ticks < kTicks) {
    task.tick();
    g_ticks = g_ticks + 1;
  }
}

extern "C" {
extern std::uint32_t _estack;
void Reset_Handler();
void Default_Handler();
}
alignas(128) void (*const g_board_vectors[16])() = {
    reinterpret_cast<void (*)()>(&_estack), Reset_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, nullptr, nullptr, nullptr, nullptr, Default_Handler, Default_Handler,
    nullptr, Default_Handler, board_systick_handler};

int main() {
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED08u) = reinterpret_cast<std::uint32_t>(g_board_vectors);  // VTOR
  syst_rvr() = kSysTickPeriod - 1;
  syst_cvr() = 0;
  syst_csr() = 0x7;  // processor clock, interrupt, enabled
  while (g_ticks < kTicks) asm volatile("wfi" ::: "memory");
  syst_csr() = 0;
  const bool near = std::fabs(g_level_cm - 10.0f) < 1.0f;
  fw::exit(pump.bad ? 1 : near ? 0 : 3);
}
