# SPDX-License-Identifier: BSD-3-Clause
"""``python -m nanfsmc paper --out DIR``: see nanfsmc.cli."""
import sys

from .cli import main

sys.exit(main())
