// SPDX-License-Identifier: BSD-3-Clause
// Vector table and reset handler for a Cortex-M4F: copy .data, zero .bss, enable the FPU (CP10,
// CP11 full access), run the static constructors, call main(). Nothing else: no heap, no libc init.
#include <cstdint>

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void Default_Handler() {
  for (;;) {
  }
}
}

__attribute__((section(".isr_vector"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(&_estack), Reset_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, nullptr, nullptr, nullptr, nullptr, Default_Handler, Default_Handler,
    nullptr, Default_Handler, Default_Handler};

extern "C" void Reset_Handler() {
  std::uint32_t* src = &_sidata;
  for (std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u) |= (0xFu << 20);  // CPACR: FPU on
  asm volatile("dsb\n isb");
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  main();
  for (;;) {
  }
}
