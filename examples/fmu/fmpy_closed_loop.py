# SPDX-License-Identifier: BSD-3-Clause
"""The NANFSMC controller FMU in a closed loop run by FMPy: the FMU (built by the C++ build into
build/fmu/) computes the pump voltage, nanfsmc's CoupledTank integrates the tank over each sample
(the rig's integrator, CoupledTank.step_zoh); the commands are then compared with nf.simulate's on
the same benchmark.
    python examples/fmu/fmpy_closed_loop.py [path/to/nanfsmc_paper.fmu] [benchmark 1|2]"""
import pathlib
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import nanfsmc as nf

root = pathlib.Path(__file__).resolve().parents[2]
path = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "fmu" / "nanfsmc_paper.fmu")
benchmark = int(sys.argv[2]) if len(sys.argv) > 2 else 1

# [fmpy]
md = read_model_description(path)
vr = {v.name: v.valueReference for v in md.modelVariables}
fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName="nanfsmc")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.setReal([vr["u_max"]], [12.0])  # any parameter of the field table, by its Python keyword
fmu.exitInitializationMode()

plant, scenario = nf.CoupledTank(), nf.benchmark(benchmark)
Ts = float(md.defaultExperiment.stepSize)  # the communication step is the sample time: 0.01 s
n = round(scenario.duration_s / Ts)
reference = np.ravel(nf.simulate(plant, nf.Nanfsmc(), scenario, nf.paper_rig()).reference)
x, t = np.zeros(2), 0.0
commands = np.empty(n)
for k in range(n):
    fmu.setReal([vr["reference"], vr["measurement"]], [reference[k], plant.output(x)[0]])
    fmu.doStep(currentCommunicationPoint=t, communicationStepSize=Ts)
    commands[k] = fmu.getReal([vr["command"]])[0]
    x = np.ravel(plant.step_zoh(x, commands[k], Ts, 1))
    t = (k + 1) * Ts
    for t_d, state, delta in scenario.disturbances:  # water poured into a tank
        if abs(t - t_d) < 1e-9:
            x[state] = min(x[state] + delta, plant.height_cm)
fmu.terminate()
fmu.freeInstance()
# [fmpy]

trace = nf.simulate(plant, nf.Nanfsmc(), scenario, nf.paper_rig())
diff = float(np.max(np.abs(commands - np.ravel(trace.command))))
print(f"benchmark {benchmark}: {n} FMU steps, final level {plant.output(x)[0]:.3f} cm, "
      f"max |u_FMU - u_simulate| = {diff:.3g} V")
raise SystemExit(0 if diff <= 1e-12 else 1)
