# SPDX-License-Identifier: BSD-3-Clause
"""03 - State as data (the pair of 03_warm_start.cpp): learn on one controller, save its state,
restore it into a new one (or pickle the controller to a worker), and use the functional step."""
import pickle

import nanfsmc as nf

plant = nf.CoupledTank()
learner = nf.Nanfsmc()
x = [0.0, 0.0]
for _ in range(20000):  # 200 s at 10 cm: the weights learn the pump voltage
    u, _ = learner.step(10.0, x[1], 0.01)
    x = plant.step_zoh(x, u, 0.01, 4)
saved = learner.state()  # a dict of NumPy arrays and numbers: {'w': array(15), ..., 'u_last': ...}

restored = nf.Nanfsmc(**learner.params)
restored.set_state(saved)                       # validated: keys, shapes, finite, within limits
shipped = pickle.loads(pickle.dumps(learner))   # params + state: what a process pool receives
a, _ = learner.step(10.0, x[1], 0.01)
b, _ = restored.step(10.0, x[1], 0.01)
c, _ = shipped.step(10.0, x[1], 0.01)
d, _, _ = restored.next(saved, 10.0, x[1], 0.01)  # functional: (command, status, next state)
print(f"u_hat learned: {restored.diagnostics.u_hat:.4f} V; commands after the restore: {a:.6f}, {b:.6f}, {c:.6f} V; next(): {d:.6f} V")
raise SystemExit(0 if a == b == c == d else 1)
