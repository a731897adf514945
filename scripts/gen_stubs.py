# SPDX-License-Identifier: BSD-3-Clause
"""Generates the type stubs of nanfsmc._core (python/nanfsmc/_core/*.pyi) from the built module.

pybind11-stubgen writes the stubs from the module's signatures and docstrings; the constructors
that take keyword arguments from a C++ field table (controllers, plants, the rig) are then given
their real keyword-only signature, read from the class's ``__signature__`` (set by the module from
the same table), so the keywords, their types and defaults in the stub are the C++ declaration's.
tests/python/test_stubs.py checks that the stubs in the tree equal what this script writes, and
runs mypy.stubtest on them.

    python scripts/gen_stubs.py            # rewrite python/nanfsmc/_core/
    python scripts/gen_stubs.py --check    # exit 1 when they differ
"""
from __future__ import annotations

import enum
import inspect
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "python" / "nanfsmc" / "_core"


def annotation(p: inspect.Parameter) -> str:
    d = p.default
    if d is None:
        return "float | None"
    if isinstance(d, enum.Enum):
        return f"{type(d).__name__} | str"
    if isinstance(d, bool):
        return "bool"
    if isinstance(d, int):
        return "int"
    if isinstance(d, float):
        return "float"
    if isinstance(d, np.ndarray):
        return "float | numpy.typing.ArrayLike"
    return "typing.Any"


def typed_init(cls: type) -> str:
    params = ", ".join(f"{n}: {annotation(p)} = ..." for n, p in inspect.signature(cls).parameters.items())
    return f"def __init__(self, *, {params}) -> None:"


def enum_block(name: str, cls: type) -> str:
    """The stub of a Python enum the module makes from C++ declarations (members as values)."""
    base = "enum.IntFlag" if issubclass(cls, enum.IntFlag) else "str, enum.Enum"
    doc = (cls.__doc__ or "").strip()
    lines = [f"class {name}({base}):", f'    """{doc}"""']
    lines += [f"    {m} = {v.value!r}" for m, v in cls.__members__.items()]
    return "\n".join(lines) + "\n"


def replace_class(text: str, name: str, block: str) -> str:
    i = text.index(f"\nclass {name}(") + 1
    j = text.find("\nclass ", i)
    k = text.find("\ndef ", i)
    ends = [e for e in (j, k) if e != -1]
    end = min(ends) + 1 if ends else len(text)
    return text[:i] + block + text[end:]


def generate(dest: pathlib.Path) -> None:
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "nanfsmc._core", "-o", str(dest),
                    "--numpy-array-use-type-var"], check=True, capture_output=True, text=True)
    import nanfsmc._core as core

    init = dest / "nanfsmc" / "_core" / "__init__.pyi"
    text = init.read_text()
    for name, cls in vars(core).items():
        if isinstance(cls, type) and "__signature__" in vars(cls):
            head = f"\nclass {name}:"
            i = text.index(head)
            j = text.index("def __init__(self, **kwargs) -> None:", i)
            text = text[:j] + typed_init(cls) + text[j + len("def __init__(self, **kwargs) -> None:"):]
    for name, cls in vars(core).items():
        if isinstance(cls, type) and issubclass(cls, enum.Enum) and cls.__module__ == "nanfsmc._core":
            text = replace_class(text, name, enum_block(name, cls))
    # classes Python cannot construct (pybind11's default __init__ takes anything and raises TypeError)
    for name, cls in vars(core).items():
        if isinstance(cls, type) and type(cls).__name__ == "pybind11_type":
            i = text.index(f"\nclass {name}:")
            j = text.find("\nclass ", i + 1)
            body = text[i:j if j != -1 else len(text)]
            if "def __init__" in body:
                continue
            k = body.index('"""', body.index('"""') + 3) + 4 if '"""' in body else body.index(":\n") + 2
            body = (body[:k] + "    def __init__(self, *args: typing.Any, **kwargs: typing.Any) -> None:\n"
                    '        """No constructor: made by the module\'s functions only (raises TypeError)."""\n' + body[k:])
            text = text[:i] + body + text[j if j != -1 else len(text):]
    text = "".join(l for l in text.splitlines(keepends=True) if not l.startswith("__all__"))
    # unhashable classes (controllers compare by state): typeshed's spelling of __hash__ = None
    text = text.replace("    __hash__: typing.ClassVar[None] = None\n",
                        "    __hash__: typing.ClassVar[None]  # type: ignore[assignment]\n")
    if "import numpy.typing" not in text:
        text = text.replace("import numpy\n", "import numpy\nimport numpy.typing\n", 1)
    init.write_text(text)
    paper = dest / "nanfsmc" / "_core" / "paper.pyi"
    paper.write_text("".join(l for l in paper.read_text().splitlines(keepends=True) if not l.startswith("__all__")))
    # the allowlist of mypy.stubtest: what a stub cannot say, one reason per entry
    allow = ["# Written by scripts/gen_stubs.py. pybind11 classes have the metaclass pybind11_type, which has no stub:"]
    allow += [f"nanfsmc._core.{n}" for n, c in sorted(vars(core).items())
              if isinstance(c, type) and type(c).__name__ == "pybind11_type"]
    allow += ["# str-valued enums (params['form'] == 'per_sample'): typeshed's str.__new__ against Enum.__new__:"]
    allow += [f"nanfsmc._core.{n}.__new__" for n, c in sorted(vars(core).items())
              if isinstance(c, type) and issubclass(c, str) and issubclass(c, enum.Enum)]
    (dest / "nanfsmc" / "_core" / "stubtest-allowlist.txt").write_text("\n".join(allow) + "\n")


def main() -> int:
    check = "--check" in sys.argv
    with tempfile.TemporaryDirectory() as tmp:
        generate(pathlib.Path(tmp))
        new = {p.name: p.read_text() for p in (pathlib.Path(tmp) / "nanfsmc" / "_core").iterdir()}
    old = {p.name: p.read_text() for p in OUT.iterdir() if p.suffix in (".pyi", ".txt")} if OUT.exists() else {}
    if check:
        if new != old:
            print("the stubs in python/nanfsmc/_core differ from the module: run python scripts/gen_stubs.py")
            return 1
        return 0
    OUT.mkdir(parents=True, exist_ok=True)
    for f in OUT.iterdir():
        if f.suffix in (".pyi", ".txt"):
            f.unlink()
    for n, t in new.items():
        (OUT / n).write_text(t)
    print(f"wrote {', '.join(sorted(new))} to {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
