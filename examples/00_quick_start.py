# SPDX-License-Identifier: BSD-3-Clause
"""00 - The README's example: the paper's benchmark 2 on the calibrated rig, one C++ call."""
import nanfsmc as nf

controller = nf.Nanfsmc()  # the paper preset; every parameter a keyword, e.g. nf.Nanfsmc(Q_inv=0.012)
trace = nf.simulate(nf.CoupledTank(), controller, nf.benchmark(2), nf.paper_rig(1.75, 0.55, seed=1))
iae = nf.error_indices(trace.t_s, trace.reference, trace.output_measured).IAE
print(f"{len(trace.t_s)} samples, IAE {iae:.1f} {trace.output_unit} s")
command, status = nf.Nanfsmc().step(10.0, 8.5, 0.01)  # or step it yourself: (command, nf.Status)
print(f"one step: {command:.3f} {trace.input_unit}, {status!r}")
raise SystemExit(0 if 700 < iae < 1000 and not nf.is_fault(int(status)) else 1)
