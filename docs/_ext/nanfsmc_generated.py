# SPDX-License-Identifier: BSD-3-Clause
"""Writes the docs' generated fragments into docs/_build/generated/ before the pages are read, from
the installed module, so the pages that include them cannot drift from the code:

- paper_tables.md: the paper reproduction's tables (``nanfsmc.paper_study(seeds=5).tables_markdown()``,
  what examples/02_paper_reproduction and ``nanfsmc paper`` write to out/tables.md);
- status.md: every ``nf.Status`` flag, its bit and whether it is a fault (``nf.is_fault``);
- spec_keys.md: every key a study spec accepts (``nf.spec_parameters``), per plant and controller.

The paper study (about 2,500 runs) is cached by the module's version and source hash in
_build/generated/.paper_tables.key; set NANFSMC_DOCS_REGENERATE=1 to recompute it anyway.
"""
from __future__ import annotations

import hashlib
import os


def _md_escape(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _status_meanings(srcdir: str) -> dict[str, str]:
    """Each Status flag's Doxygen comment (core/status.hpp), from the XML Doxygen wrote before the build."""
    import glob
    import xml.etree.ElementTree as ET

    out: dict[str, str] = {}
    for path in glob.glob(os.path.join(srcdir, "_build", "doxygen", "xml", "namespacenanfsmc.xml")):
        for member in ET.parse(path).iter("memberdef"):
            if member.get("kind") == "enum" and member.findtext("name") == "Status":
                for v in member.iter("enumvalue"):
                    brief = v.find("briefdescription")
                    out[v.findtext("name")] = " ".join("".join(brief.itertext()).split()) if brief is not None else ""
    return out


def _status_table(nf, srcdir: str) -> str:
    meanings = _status_meanings(srcdir)
    rows = ["| flag | bit | value | kind | meaning |", "|---|---|---|---|---|"]
    for name, flag in nf.Status.__members__.items():
        v = int(flag)
        bit = "-" if v == 0 else str(v.bit_length() - 1)
        kind = "ok" if v == 0 else ("**fault**: sample rejected" if nf.is_fault(v) else "information")
        meaning = meanings.get(name, "")
        rows.append(f"| `{name}` | {bit} | `0x{v:04x}` | {kind} | {_md_escape(meaning)} |")
    return "\n".join(rows) + "\n"


def _spec_keys(nf) -> str:
    combos = [(p, c) for p in nf.plant_kinds() for c in nf.controller_kinds(p)]
    meaning: dict[str, str] = {}
    where: dict[str, list[str]] = {}
    for p, c in combos:
        for k, text in nf.spec_parameters(p, c).items():
            meaning.setdefault(k, text)
            where.setdefault(k, []).append(f"{p}/{c}")
    plants = list(dict.fromkeys(p for p, _ in combos))
    controllers = list(dict.fromkeys(c for _, c in combos))
    out = [f"Plants: {', '.join('`%s`' % p for p in plants)}. Controllers: "
           f"{', '.join('`%s`' % c for c in controllers)} (`nf.controller_kinds(plant)` lists those that fit a plant).\n"]
    for group in sorted({k.split(".", 1)[0] for k in meaning}):
        out += [f"### `{group}.*`\n", "| key | meaning | for |", "|---|---|---|"]
        for k in sorted(x for x in meaning if x.split(".", 1)[0] == group):
            tags = where[k]
            if len(tags) == len(combos):
                scope = "every plant and controller"
            else:
                ps = sorted({t.split("/")[0] for t in tags})
                cs = sorted({t.split("/")[1] for t in tags})
                if len(tags) == sum(1 for p, c in combos if p in ps and c in cs):
                    scope = f"plants {', '.join('`%s`' % x for x in ps)}; controllers {', '.join('`%s`' % x for x in cs)}"
                else:
                    scope = ", ".join(f"`{t}`" for t in tags)
            out.append(f"| `{k}` | {_md_escape(meaning[k])} | {scope} |")
        out.append("")
    return "\n".join(out) + "\n"


def _module_key(nf) -> str:
    h = hashlib.sha256(nf.__version__.encode())
    so = getattr(nf._core, "__file__", None)
    if so and os.path.exists(so):
        with open(so, "rb") as f:
            h.update(f.read())
    return h.hexdigest()


def generate(app) -> None:
    import nanfsmc as nf

    out = os.path.join(app.srcdir, "_build", "generated")
    os.makedirs(out, exist_ok=True)

    def write(name: str, text: str) -> None:
        path = os.path.join(out, name)
        old = open(path).read() if os.path.exists(path) else None
        if old != text:  # unchanged files keep their time stamp: no needless re-read of the pages
            with open(path, "w") as f:
                f.write(text)

    write("status.md", _status_table(nf, app.srcdir))
    write("spec_keys.md", _spec_keys(nf))
    key_file = os.path.join(out, ".paper_tables.key")
    key = _module_key(nf)
    have = os.path.exists(os.path.join(out, "paper_tables.md")) and os.path.exists(key_file) and \
        open(key_file).read() == key
    if not have or os.environ.get("NANFSMC_DOCS_REGENERATE") == "1":
        from sphinx.util import logging

        logging.getLogger(__name__).info("nanfsmc: running the paper study for the reproduction tables (about 2,500 runs)")
        tables = nf.paper_study(seeds=5).tables_markdown()
        write("paper_tables.md", tables)
        with open(key_file, "w") as f:
            f.write(key)


def setup(app):
    app.connect("builder-inited", generate)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
