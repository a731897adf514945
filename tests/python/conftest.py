# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures. The suite imports the *installed* package (pip install .), renders headless
(Agg) and keeps to the study's quick grid and one or two seeds so it runs in well under a minute."""
import os

import matplotlib

matplotlib.use("Agg", force=True)

import pytest  # noqa: E402

import nanfsmc as nf  # noqa: E402


@pytest.fixture(scope="session")
def quick_reproduction():
    """The reproduction with the C++ example's --quick --seeds 2 settings."""
    return nf.paper_study(quick=True, seeds=2)


@pytest.fixture(scope="session")
def rig_noisy():
    return nf.Rig(delay_s=1.0, noise_std=0.2, seed=3)


@pytest.fixture(scope="session")
def cpp_example():
    """Path of the built C++ example 02_paper_reproduction (ctest passes it), or skip."""
    path = os.environ.get("NANFSMC_CPP_EXAMPLE", "") or os.environ.get("NANFSMC_CPP_REPRODUCTION", "")
    if not path:
        pytest.skip("NANFSMC_CPP_EXAMPLE (or NANFSMC_CPP_REPRODUCTION) is not set; ctest sets it to the built "
                    "02_paper_reproduction")
    if not os.path.isfile(path):
        pytest.fail(f"NANFSMC_CPP_EXAMPLE={path} does not exist (build the target 02_paper_reproduction)")
    return path
