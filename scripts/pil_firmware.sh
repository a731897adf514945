#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the processor-in-the-loop application firmware/app/ (the robust NANFSMC in float, 100 Hz
# control task over the serial link) for QEMU's mps2-an386 (Cortex-M4F) with Debian's
# gcc-arm-none-eabi + newlib nano: -O2, -fno-exceptions -fno-rtti, -flto, no heap, and
# -ffp-contract=off (no fused multiply-add: the host's desktop run compiles the same step with
# it off too, so both evaluate every float operation alike; see docs/howto/pil.md).
# Usage: scripts/pil_firmware.sh OUT_DIR    -> OUT_DIR/pil_app.elf (the PIL application) and
#   OUT_DIR/board_app.elf (the same control task driven by the SysTick interrupt, on stand-ins for a
#   board's ADC and DAC: firmware/app/board_main.cpp); prints their flash and RAM.
# NANFSMC_PIL_OPT replaces -O2; NANFSMC_PIL_EXTRA_FLAGS are added last (e.g. -ffp-contract=fast, to
# see what fused multiply-add does to the comparison).
# Exits 77 when the toolchain is not installed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: pil_firmware.sh OUT_DIR}"
if ! command -v arm-none-eabi-g++ >/dev/null 2>&1; then
  echo "pil_firmware: arm-none-eabi-g++ not found (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib)"
  exit 77
fi
mkdir -p "$out"
fw="$root/firmware"
eigen="$(pkg-config --cflags-only-I eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
cpu=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
opt="${NANFSMC_PIL_OPT:--O2}"
read -r -a extra <<< "${NANFSMC_PIL_EXTRA_FLAGS-}"
common=("${cpu[@]}" -std=c++17 -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections
        -flto -ffp-contract=off -DNDEBUG -DEIGEN_NO_DEBUG -Wall -Wextra -I"$root/include" $eigen "$opt" "${extra[@]}")
link_app() {  # link_app <name> <main source>
  local name="$1" objs=()
  for src in "$2" startup f2d; do
    local lto=()
    [ "$src" = f2d ] && lto=(-fno-lto)  # as in scripts/firmware_size.sh
    local o="$out/${name}_$(basename "$src").o"
    arm-none-eabi-g++ "${common[@]}" "${lto[@]}" -c "$fw/$src.cpp" -o "$o"
    objs+=("$o")
  done
  arm-none-eabi-g++ "${cpu[@]}" -flto "$opt" -nostartfiles -T "$fw/link.ld" --specs=nano.specs --specs=nosys.specs \
    -Wl,--gc-sections "${objs[@]}" -Wl,-Map="$out/$name.map" -o "$out/$name.elf"
}
link_app board_app app/board_main
link_app pil_app app/main
section() { arm-none-eabi-size -A "$1" | awk -v s="$2" '$1 == s { print $2; f = 1 } END { if (!f) print 0 }'; }
for name in pil_app board_app; do
  elf="$out/$name.elf"
  flash=$(( $(section "$elf" .isr_vector) + $(section "$elf" .text) + $(section "$elf" .rodata) + $(section "$elf" .data) + $(section "$elf" .init_array) + $(section "$elf" .ARM.exidx) ))
  ram=$(( $(section "$elf" .data) + $(section "$elf" .bss) ))
  echo "pil_firmware: $elf ($opt): flash $flash B, RAM (.data+.bss) $ram B"
done
