# SPDX-License-Identifier: BSD-3-Clause
"""04 - A whole closed-loop run on the virtual rig (the pair of 04_closed_loop.cpp): a Scenario
(reference steps, a disturbance), a Rig (sample time, delay, noise, pump limits), nf.simulate ->
Trace (the run is one C++ call), then the error indices and the transients of each event."""
import nanfsmc as nf

# [closed-loop]
plant = nf.CoupledTank()   # the paper's tank (Table I)
controller = nf.Nanfsmc()  # the paper preset
scenario = nf.Scenario(
    name="two steps and a disturbance",
    duration_s=400.0,
    reference=[(0.0, 10.0), (200.0, 18.0)],  # y_d: 10 cm, 18 cm from 200 s
    disturbances=[(300.0, 1, 5.0)],          # at 300 s, 5 cm of water poured into tank 2 (state 1)
)
rig = nf.Rig(Ts_s=0.01, substeps=1, delay_s=1.75, noise_std=0.55, seed=1, u_min=0.0, u_max=12.0)

trace = nf.simulate(plant, controller, scenario, rig)
m = nf.error_indices(trace.t_s, trace.reference, trace.output_true)
events = nf.transients(trace.t_s, trace.reference, trace.output_true, [0.0, 200.0, 300.0], 0.5)
# [closed-loop]
print(f"{scenario.name}: {len(trace.t_s)} samples, IAE {m.IAE:.1f} {trace.output_unit} s, MAE {m.MAE:.3f}")
for e in events:
    print(f"  event at {e.t_event_s:5.0f} s: target {e.target:4.1f}, peak {e.peak:5.2f}, "
          f"trough {e.trough:5.2f}, settling {e.settling_s:5.1f} s")
settled = all(e.settling_s == e.settling_s for e in events)  # not NaN
raise SystemExit(0 if 17.5 < trace.output_true[-1] < 18.5 and settled else 1)
