# SPDX-License-Identifier: BSD-3-Clause
"""Lets Breathe's ``doxygenfile`` name a header by its path (``nanfsmc/plants/quadruple_tank.hpp``).

Breathe 5 matches a doxygenfile argument against the file compound's *name*, which Doxygen gives
as the bare file name, so two headers of the same name (plants/ and presets/ both have
quadruple_tank.hpp and dc_motor_arm.hpp) cannot be told apart. This matches a path against the
compound's <location file=...> instead (a bare name still matches the name, as before).
"""
from __future__ import annotations

import breathe.directives.file as _file
from breathe import parser, renderer


def _file_finder_filter(filename, d_parser, project_info, index, matches) -> None:
    with_dir = "/" in filename
    for c in index.file_compounds:
        if not with_dir and not _file.path_matches(c.name, filename):
            continue
        if with_dir and c.name != filename.rsplit("/", 1)[1]:
            continue
        for cd in d_parser.parse_compound(c.refid, project_info).root.compounddef:
            if cd.kind != parser.DoxCompoundKind.file:
                continue
            if with_dir and not _file.location_matches(cd.location, filename):
                continue
            matches.append([renderer.TaggedNode(None, cd)])


def setup(app):
    _file.file_finder_filter = _file_finder_filter
    return {"parallel_read_safe": True, "parallel_write_safe": True}
