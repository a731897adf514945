# SPDX-License-Identifier: BSD-3-Clause
"""Counts the instructions of each control step of the PIL firmware exactly, from QEMU's log of every
executed instruction (-singlestep -d exec,nochain), as a check of the SysTick-under-icount count
that the firmware reports: from the entry of the controller's step() to the return into its caller.

Usage: python scripts/pil_count_instructions.py [BUILD_DIR] [SAMPLES]   (default: build, 1300)
Needs build/tests/pil_host and build/pil/pil_app.elf (cmake --build build --target pil_host pil_firmware).
"""
import os
import statistics
import subprocess
import sys
import tempfile


def main(build: str, samples: int) -> None:
    elf = os.path.join(build, "pil", "pil_app.elf")
    host = os.path.join(build, "tests", "pil_host")
    nm = subprocess.run(["arm-none-eabi-nm", "-S", elf], capture_output=True, text=True, check=True).stdout
    # the controller's step (AdaptiveNeuralSmc<...>::step, a function of its own in the -O2 image)
    steps = [ln.split() for ln in nm.splitlines() if "AdaptiveNeuralSmc" in ln and "4step" in ln and ln.split()[2] in "tT"]
    if len(steps) != 1:
        sys.exit(f"pil_count_instructions: expected one step() symbol in {elf}, found {len(steps)}")
    start = int(steps[0][0], 16)
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "exec.log")
        env = dict(os.environ, NANFSMC_PIL_QEMU_ARGS=f"-singlestep -d exec,nochain -D {log}")
        subprocess.run([host, "--qemu", "qemu-system-arm", "--elf", elf, "--samples", str(samples)],
                       env=env, check=True, stdout=subprocess.DEVNULL)
        counts, count, ret, prev = [], None, None, None
        with open(log) as f:
            for line in f:
                parts = line.split("[", 1)
                if len(parts) < 2 or "/" not in parts[1]:
                    continue
                pc = int(parts[1].split("/")[1], 16)
                if count is None:
                    if pc == start and prev is not None:
                        count, ret = 1, prev + 4  # entered by a 32-bit bl at prev
                elif pc == ret:
                    counts.append(count)
                    count = None
                else:
                    count += 1
                prev = pc
    late = counts[1100:] or counts  # after the 11 s start-up
    print(f"pil_count_instructions: {len(counts)} steps; median {statistics.median(counts):.0f} instructions, "
          f"after the start-up {statistics.median(late):.0f}, min {min(counts)}, max {max(counts)}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build", int(sys.argv[2]) if len(sys.argv) > 2 else 1300)
