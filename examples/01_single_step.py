# SPDX-License-Identifier: BSD-3-Clause
"""01 - Driving the controller yourself, one sample at a time (the pair of 01_single_step.cpp).
Configure once (keywords, validated), then call step() every Ts: it returns the pump command [V]
and a nf.Status; a bad sample is rejected and the last command held."""
import math

import nanfsmc as nf

controller = nf.Nanfsmc()  # the paper preset; any parameter as a keyword, e.g. nf.Nanfsmc(Q_inv=0.01)
plant = nf.CoupledTank()   # stands in for the real tank
x = [0.0, 0.0]
Ts_s = 0.01
for k in range(30001):
    t_s = Ts_s * k
    reference = 10.0 if t_s < 150 else 15.0
    measurement = math.nan if k == 12000 else x[1]  # a sensor glitch at k = 12000
    command, status = controller.step(reference, measurement, Ts_s)
    if nf.is_fault(int(status)):
        print(f"t = {t_s:6.2f} s: sample rejected ({status!r}), holding u = {command:.3f} V")
    if k % 2500 == 0:
        d = controller.diagnostics
        print(f"t = {t_s:6.1f} s  y_d = {reference:5.1f} cm  y = {x[1]:6.2f} cm  u = {command:5.2f} V  "
              f"(u_hat {d.u_hat:5.2f}, u_sd {d.u_sd:+5.2f}, delta_bar {d.delta_bar:.2f})")
    x = plant.step_zoh(x, command, Ts_s, 4)
raise SystemExit(0 if abs(x[1] - 15.0) < 0.5 else 1)
