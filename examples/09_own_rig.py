# SPDX-License-Identifier: BSD-3-Clause
"""09 - Bring your own rig: record -> identify -> validate -> tune the three controllers on the
identified rig -> compare -> export the tuned NANFSMC as a firmware preset.

The "user's rig" here is the project's virtual rig with hidden values that differ from the paper's
(C1 = 0.63, C2 = 0.47, Kp = 9.1 cm^3/(s V), a 1.5 s transport delay, 0.3 cm sensor noise quantised to
0.05 cm, a level sensor reading 1.2 cm high, a pump that saturates at 3.8 V) running NANFSMC on
benchmark 1 at 20 Hz. Its logger stamps the samples with 2 ms of clock jitter, drops 2 % of the
readings, and writes the command the controller asked for, before the pump's saturation. The
identification sees only the CSV-like columns t, u, y and the pump's limits. Needs the 'identify' and
'studies' extras (scipy, pandas, optuna)."""
import os
import sys
import tempfile
import warnings

import numpy as np

import nanfsmc as nf
from nanfsmc import export, identify, tuning

HIDDEN = {"C1": 0.63, "C2": 0.47, "Kp_cm3_s_V": 9.1, "delay_s": 1.5, "offset": 1.2, "noise_std": 0.3}
PUMP_MAX_V = 3.8

# [record]
rig = nf.Rig(Ts_s=0.05, substeps=4, delay_s=HIDDEN["delay_s"], noise_std=HIDDEN["noise_std"], seed=7,
             u_min=0.0, u_max=PUMP_MAX_V, quantization=0.05)
plant = nf.CoupledTank(C1=HIDDEN["C1"], C2=HIDDEN["C2"], Kp_cm3_s_V=HIDDEN["Kp_cm3_s_V"])
with warnings.catch_warnings():
    warnings.simplefilter("ignore", nf.RigLimitsWarning)  # the pump saturating is part of the story
    trace = nf.simulate(plant, nf.Nanfsmc(), nf.benchmark(1), rig)
rng = np.random.default_rng(7)
t = np.asarray(trace.t_s) + rng.normal(0.0, 0.002, len(trace.t_s))            # logger clock jitter
asked = np.asarray(trace.u_hat).ravel() + np.asarray(trace.u_sd).ravel()      # before the pump's limit
y = np.asarray(trace.output_measured).ravel() + HIDDEN["offset"]              # the sensor's offset
y[rng.random(y.size) < 0.02] = np.nan                                         # dropped readings
recording = {"t": t, "u": asked, "y": y}
# [record]
print(f"recording: {t.size} samples over {t[-1]:.0f} s, {np.mean(asked > PUMP_MAX_V):.1%} of commands above the "
      f"pump's {PUMP_MAX_V} V, {np.mean(np.isnan(y)):.1%} readings missing")

# [identify]
res = identify.identify(recording, "coupled_tank", time="t", command="u", output="y",
                        free=["C1", "C2", "Kp_cm3_s_V"], u_min=0.0, u_max=PUMP_MAX_V, holdout=0.25)
v = res.validate()  # the held-out last quarter: fit %, residual whiteness, the ARX baseline
# [identify]
print(f"{'':12s} {'hidden':>8s} {'identified':>22s}")
for k in ("C1", "C2", "Kp_cm3_s_V", "delay_s", "offset"):
    print(f"{k:12s} {HIDDEN[k]:8.4g} {res.params[k]:12.4g} +- {res.stderr[k]:.2g}")
print(f"{'noise_std':12s} {HIDDEN['noise_std']:8.4g} {res.noise_std:12.4g}")
print(f"held-out fit: {v.fit_percent:.1f} % nonlinear, {v.baseline_fit_percent:.1f} % {v.baseline['name']}; "
      f"{100 * v.acf_outside:.0f} % of residual lags outside the 99 % band")

out = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="own_rig_")
os.makedirs(out, exist_ok=True)
res.save(os.path.join(out, "rig.toml"))  # python -m nanfsmc study OUT/rig.toml --out ... runs it

# [tune]
spec = res.spec()  # plant.* and rig.* keys of the identified rig
draw = {k: v for k, v in spec.items() if k.startswith("plant.")}
rig_keys = {k: v for k, v in spec.items() if k.startswith("rig.")}
extra = {"controller.u_max": PUMP_MAX_V}  # every controller knows the pump's limit
evaluate = tuning.core_evaluator()
compare = {}
for c in tuning.CONTROLLERS:
    tuned = tuning.tune_controller(c, evaluate, trials=8, seed=1, train_seeds=(11,), train_draws=[draw], rig=rig_keys,
                                   extra=extra)
    paper = tuning.validate(c, tuning.PAPER_VALUES[c], evaluate, seeds=(21, 22), draws=[draw], rig=rig_keys, extra=extra)
    mine = tuning.validate(c, tuned["params"], evaluate, seeds=(21, 22), draws=[draw], rig=rig_keys, extra=extra)
    compare[c] = (paper["b2_iae_true"], mine["b2_iae_true"], tuned["params"])
# [tune]
print("benchmark 2 on the identified rig, true IAE [cm s] (held-out seeds): paper-tuned -> tuned here")
for c, (p, m, _) in compare.items():
    print(f"  {c:8s} {p:8.1f} -> {m:8.1f}")

# [export]
tuned_toml = os.path.join(out, "tuned.toml")
with open(tuned_toml, "w") as f:
    f.write("# SPDX-License-Identifier: BSD-3-Clause\n[base]\n")
    for k, val in {**compare["nanfsmc"][2], **extra}.items():
        f.write(f'"{k}" = {val!r}\n')
header = export.write_header("nanfsmc", tuned_toml, os.path.join(out, "my_preset.hpp"))
# the same as: python -m nanfsmc export --controller nanfsmc --params OUT/tuned.toml --out OUT/my_preset.hpp
# [export]
print(f"wrote {out}/rig.toml, {out}/tuned.toml and {header}")

# the truth within 3 standard errors and 5 %, a better held-out fit than the linear model, tuning that helps
ok = all(abs(res.params[k] - HIDDEN[k]) <= 3 * res.stderr[k] for k in ("C1", "C2", "Kp_cm3_s_V", "delay_s", "offset"))
ok &= all(abs(res.params[k] / HIDDEN[k] - 1) < 0.05 for k in ("C1", "C2", "Kp_cm3_s_V"))
ok &= v.fit_percent > v.baseline_fit_percent and all(m <= p for p, m, _ in compare.values())
sys.exit(0 if ok else 1)
