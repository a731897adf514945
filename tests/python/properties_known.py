# SPDX-License-Identifier: BSD-3-Clause
"""Error messages that Hypothesis finds (tests/python/test_properties.py, the CI example count) naming
no argument, while they wait for a fix: each entry is an xfail(strict=True) of
test_every_error_names_the_argument with the shortest call found, so it must go as soon as its
messages are fixed (the test then passes and the strict mark fails it). None is known today."""

KNOWN: dict = {}
