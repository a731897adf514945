# SPDX-License-Identifier: BSD-3-Clause
"""The README's code is the examples' code: each ```cpp / ```python block is the whole file that the
line before it names (an example the suite builds and runs), so the README cannot drift from it;
and the README stays a short entry page (the rest is the documentation site)."""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()


def _blocks():
    for m in re.finditer(r"^```(cpp|python)\n(.*?)^```$", README, re.M | re.S):
        before = README[:m.start()].rstrip().splitlines()[-1]
        named = re.search(r"`(examples/[\w./]+\.(?:cpp|py))`", before)
        yield m.group(1), m.group(2), named.group(1) if named else None


def test_every_code_block_is_an_example_file():
    blocks = list(_blocks())
    assert {lang for lang, _, _ in blocks} == {"cpp", "python"}, "one C++ and one Python example expected"
    for lang, code, path in blocks:
        assert path, f"a ```{lang} block without the example file it shows on the line before it"
        assert code.rstrip("\n") == (ROOT / path).read_text().rstrip("\n"), f"the README's {lang} block differs from {path}"


def test_readme_is_short_and_keeps_its_quick_start():
    assert len(README.splitlines()) <= 200
    assert re.search(r"^## Quick start$", README, re.M)
    assert "bash scripts/reproduce.sh" in README and "bash scripts/test.sh" in README
    assert "bash scripts/docs.sh" in README and "http.server -d docs/_build/html" in README
