# SPDX-License-Identifier: BSD-3-Clause
"""08 - A study on the engine: specs as data (a grid and random plant draws), run locally on every
core, one row per spec as a pandas DataFrame and Parquet files (the 'studies' extra: pandas,
pyarrow). The same call runs on a Dask cluster with executor=Client(...).get_executor()."""
import sys
import tempfile

import nanfsmc as nf
from nanfsmc import study

# [study]
specs = study.grid({"plant": "coupled_tank", "scenario": "benchmark2"},
                   {"controller": ["nanfsmc", "ansmc", "pid"], "rig.delay_s": [1.5, 2.0], "rig.seed": [1]})
specs += study.random_draws({"controller": "nanfsmc"}, {"plant.C1": ("relative", 0.55, 0.3)}, n=4, seed=1)
with tempfile.TemporaryDirectory() as out:
    df = study.run(specs, out=out, progress=False)  # one row per spec; rows also as Parquet under out/rows
    iae = df.groupby("controller")["iae"].mean()
# on a cluster: study.run(specs, executor=dask.distributed.Client(addr).get_executor())
# [study]
print(iae.to_string())
print("parameters a spec may set, e.g.:", sorted(nf.spec_parameters("coupled_tank", "nanfsmc"))[:5])
sys.exit(0 if len(df) == len(specs) and df["error"].fillna("").eq("").all() else 1)
