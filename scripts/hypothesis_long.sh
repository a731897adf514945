#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The property-based tests of the Python surface (tests/python/test_properties.py) with many more
# generated calls than CI's: NANFSMC_HYPOTHESIS_EXAMPLES per public callable (default 500; CI: 12).
# Still derandomized (a fixed seed): a failure found here is found again by the same command.
#
#   bash scripts/hypothesis_long.sh                      # 500 examples per callable
#   NANFSMC_HYPOTHESIS_EXAMPLES=5000 bash scripts/hypothesis_long.sh -x -k simulate
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export NANFSMC_HYPOTHESIS_EXAMPLES="${NANFSMC_HYPOTHESIS_EXAMPLES:-500}"
echo "hypothesis_long: ${NANFSMC_HYPOTHESIS_EXAMPLES} examples per public callable"
exec "$root/.venv/bin/python" -m pytest -q "$root/tests/python/test_properties.py" "$@"
