"""Native CSV polars (this project's own form): reader, writer and sniffer.

Layout::

    # name: NACA 0012
    # source: where the numbers come from
    # measured: / computed: / corrected: / extrapolated: / note:  (kept as notes)
    # reynolds: 6e6              (a table with several: the default one)
    # mach: 0.15                 (Mach number of a single-Mach table)
    # symmetric: true            (mirror a symmetric section's data)
    # compressibility: prandtl-glauert | karman-tsien | none | compressible-stall
    # thickness: 0.12            (t/c [-], or none: needed by compressible-stall)
    alpha_deg,cl,cd              (or alpha_deg[,reynolds][,mach],cl,cd[,cm])
    -4.04,-0.4417,0.00871
    ...

Measured incidences are kept; rows inside (-90, 90) deg are extended to
360 deg with Viterna & Corrigan (1982) (helicalc.airfoil.corrections.extend_360);
rows that already cover -180 to 180 deg (or 0 to 180 deg of a symmetric
section, mirrored) are used as they are. format_csv_polar writes a TablePolar
or PolarSet in this form (every incidence of its -180..180 grid, values
exactly), which reads back to the same numbers (incidences to round-off).

read_csv_polar_set gives every table of a file (one per value of its
reynolds column) as a PolarSet; read_csv_polar the table at the file's
default Reynolds number.
"""

from __future__ import annotations

import csv
import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from helicalc.airfoil.corrections import COMPRESSIBILITY_MODELS
from helicalc.airfoil.polar import TablePolar, needs_incidence
from helicalc.airfoil.reynolds import PolarSet, polar_for_reynolds
from helicalc.airfoil.table import LIMITS, PolarFileError, build_table, check_value, check_values, sorted_unique

NO_THICKNESS = "none"  # the thickness key's value for "no drag rise"

_NOTE_KEYS = ("measured", "computed", "corrected", "extrapolated", "note")
_TRUE = {"true", "yes", "1"}
_FALSE = {"false", "no", "0"}


def _metadata_value(path, line_no, key, value):
    if key == "thickness" and value.lower() == NO_THICKNESS:
        return NO_THICKNESS
    if key in ("reynolds", "mach", "thickness"):
        try:
            number = float(value)
        except ValueError:
            extra = " or none" if key == "thickness" else ""
            raise PolarFileError(path, line_no, f"'{key}' must be a number{extra}, got {value!r}") from None
        if not math.isfinite(number) or number < 0:
            raise PolarFileError(path, line_no, f"'{key}' must be a finite number >= 0")
        return check_value(path, line_no, key, number)
    if key == "symmetric":
        if value.lower() in _TRUE:
            return True
        if value.lower() in _FALSE:
            return False
        raise PolarFileError(path, line_no, "'symmetric' must be true or false")
    if key == "compressibility":
        if value not in COMPRESSIBILITY_MODELS:
            allowed = ", ".join(COMPRESSIBILITY_MODELS)
            raise PolarFileError(path, line_no, f"'compressibility' must be one of {allowed}")
        return value
    return value


def _parse_csv(path: Path):
    """(metadata, notes, {column: values}, line numbers of the rows) of a native CSV file."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise PolarFileError(path, None, f"cannot read polar file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise PolarFileError(path, None, "not a text polar file (not UTF-8)") from None
    metadata = {}
    notes = []
    data_lines = []
    for line_no, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            body = stripped[1:].strip()
            if ":" in body:
                key, _, value = body.partition(":")
                key = key.strip().lower()
                if key in _NOTE_KEYS:
                    notes.append(f"{key}: {value.strip()}")
                    continue
                metadata[key] = _metadata_value(path, line_no, key, value.strip())
            continue
        data_lines.append((line_no, stripped))
    if not data_lines:
        raise PolarFileError(path, None, "no header row (expected alpha_deg,cl,cd)")
    header_line, header = data_lines[0]
    columns = [c.strip().lower() for c in next(csv.reader([header]))]
    for required in ("alpha_deg", "cl", "cd"):
        if required not in columns:
            raise PolarFileError(
                path,
                header_line,
                f"missing column '{required}' (columns: alpha_deg[,reynolds][,mach],cl,cd[,cm])",
            )
    if len(set(columns)) != len(columns):
        raise PolarFileError(path, header_line, "a column name appears twice")
    rows = []
    line_of_row = []
    width = len(columns)
    for line_no, row_text in data_lines[1:]:
        # plain rows split on commas; a row with quotes goes through the csv module
        cells = row_text.split(",") if '"' not in row_text else next(csv.reader([row_text]))
        if len(cells) != width:
            raise PolarFileError(path, line_no, f"expected {width} values, got {len(cells)}")
        try:
            rows.append(list(map(float, cells)))
        except ValueError:
            for column, cell in zip(columns, cells):
                try:
                    float(cell)
                except ValueError:
                    raise PolarFileError(path, line_no, f"'{column}' is not a number: {cell!r}") from None
        line_of_row.append(line_no)
    if len(line_of_row) < 2:
        raise PolarFileError(path, None, "a polar needs at least two rows")
    table = np.array(rows, dtype=float).reshape(len(rows), width)
    lines = np.array(line_of_row)
    bad = np.flatnonzero(~np.all(np.isfinite(table), axis=1))
    if bad.size:
        k = int(bad[0])
        column = int(np.flatnonzero(~np.isfinite(table[k]))[0])
        text = data_lines[1 + k][1]
        cell = (text.split(",") if '"' not in text else next(csv.reader([text])))[column]
        raise PolarFileError(path, int(lines[k]), f"'{columns[column]}' is not finite: {cell!r}")
    arrays = {c: table[:, k].copy() for k, c in enumerate(columns)}
    for column, values in arrays.items():
        if column in LIMITS and column != "mach":  # Mach is checked per table, below
            check_values(path, lines, column, values)
    return metadata, tuple(notes), arrays, lines


def _csv_table(path, metadata, notes, arrays, lines, select, reynolds, label="") -> TablePolar:
    """The TablePolar of the rows select (a boolean mask) of a parsed CSV file."""
    alpha = arrays["alpha_deg"][select]
    lines = lines[select]
    cl_all, cd_all = arrays["cl"][select], arrays["cd"][select]
    symmetric = bool(metadata.get("symmetric", False))
    if "mach" in arrays:
        mach_col = arrays["mach"][select]
        check_values(path, lines, "mach", mach_col)
        mach_values = sorted_unique(mach_col)
    else:
        mach_col = np.full(alpha.size, float(metadata.get("mach", 0.0)))
        mach_values = mach_col[:1]
    alpha_rows, cl_rows, cd_rows = [], [], []
    for m in mach_values:
        sel = mach_col == m
        a_m = alpha[sel]
        where = f"{label}Mach {m:g}: " if (label or mach_values.size > 1) else ""
        step = np.diff(a_m)
        if np.any(step <= 0):
            bad = lines[sel][1:][step <= 0][0]
            raise PolarFileError(
                path, int(bad), f"{where}alpha_deg must increase strictly within each Mach number"
            )
        if a_m.size < 2:
            raise PolarFileError(path, int(lines[sel][0]), f"{where}at least two rows are needed")
        full = math.isclose(a_m[0], -180.0, abs_tol=1e-9) and math.isclose(a_m[-1], 180.0, abs_tol=1e-9)
        half = symmetric and a_m[0] >= 0 and math.isclose(a_m[-1], 180.0, abs_tol=1e-9)
        if not (full or half) and (a_m[0] <= -90 or a_m[-1] >= 90):
            k = 0 if a_m[0] <= -90 else -1
            raise PolarFileError(
                path,
                int(lines[sel][k]),
                f"{where}alpha_deg must lie inside (-90, 90), or cover -180 to 180 "
                "(0 to 180 for a symmetric section)",
            )
        if a_m[0] < -180 - 1e-9 or a_m[-1] > 180 + 1e-9:
            k = 0 if a_m[0] < -180 else -1
            raise PolarFileError(path, int(lines[sel][k]), f"{where}alpha_deg beyond -180..180")
        alpha_rows.append(a_m)
        cl_rows.append(cl_all[sel])
        cd_rows.append(cd_all[sel])
    thickness = metadata.get("thickness")
    polar = build_table(
        alpha_rows,
        cl_rows,
        cd_rows,
        mach_values,
        symmetric=symmetric,
        compressibility=metadata.get("compressibility", "prandtl-glauert"),
        reynolds=reynolds,
        name=str(metadata.get("name", path.stem)),
        source=str(metadata.get("source", "")),
        thickness=None if thickness == NO_THICKNESS else thickness,
        path=path,
    )
    return replace(polar, notes=notes)


def read_csv_polar_set(path):
    """Read a native CSV polar into a PolarSet: one table per value of its reynolds [-]
    column, or a set of one (format in the module docstring; alpha_deg [deg], the rest
    [-]); extended to 360 deg by Viterna & Corrigan (1982) where the rows stop short."""
    path = Path(path)
    metadata, notes, arrays, lines = _parse_csv(path)
    if needs_incidence(metadata.get("compressibility", "prandtl-glauert")) and "thickness" not in metadata:
        raise PolarFileError(path, None, f"'compressibility: {metadata['compressibility']}' needs the "
                             "section thickness: a '# thickness:' line (t/c, e.g. 0.12, or none)")
    name = str(metadata.get("name", path.stem))
    source = str(metadata.get("source", ""))
    if "reynolds" not in arrays:
        polar = _csv_table(
            path, metadata, notes, arrays, lines, np.ones(lines.size, bool), metadata.get("reynolds")
        )
        return PolarSet.of(polar)
    re_col = arrays["reynolds"]
    bad = np.flatnonzero(~(re_col > 0))
    if bad.size:
        raise PolarFileError(path, int(lines[bad[0]]), "'reynolds' must be > 0")
    tables = []
    for re in sorted_unique(re_col):
        select = re_col == re
        tables.append(
            _csv_table(path, metadata, notes, arrays, lines, select, float(re), f"Re {re:g}, ")
        )
    first = tables[0]
    for table in tables[1:]:
        if not np.array_equal(table.mach, first.mach):
            line = int(lines[re_col == table.reynolds][0])
            raise PolarFileError(
                path,
                line,
                f"Re {table.reynolds:g} has Mach numbers {table.mach.tolist()}, Re "
                f"{first.reynolds:g} has {first.mach.tolist()}: every Reynolds number needs the same",
            )
    default = metadata.get("reynolds", first.reynolds)
    if not default > 0:
        raise PolarFileError(path, None, "'reynolds' (the default Reynolds number) must be > 0")
    return PolarSet(tuple(tables), float(default), name, source)


def read_csv_polar(path) -> TablePolar:
    """Read a native CSV polar (format in the module docstring); a file with several
    Reynolds numbers [-] gives its table at the default one (polar_for_reynolds)."""
    return polar_for_reynolds(read_csv_polar_set(path))


def _alpha_text(alpha_rad: float) -> str:
    """The incidence in degrees: short (to 1e-9 deg) when that reads back to the same radians."""
    degrees = math.degrees(alpha_rad)
    short = round(degrees, 9) + 0.0
    return repr(short) if math.radians(short) == alpha_rad else repr(degrees + 0.0)


def format_csv_polar(polars) -> str:
    """Native CSV text of a TablePolar or PolarSet: metadata lines (name, source, notes,
    reynolds, mach of a single-Mach table, compressibility) and every (alpha, mach) point of
    each table, with a reynolds [-] column when there are several tables. Values are
    written exactly (repr), incidences [deg] to round-off."""
    polar_set = polars if isinstance(polars, PolarSet) else PolarSet.of(polars)
    first = polar_set.polars[0]
    several = len(polar_set.polars) > 1
    lines = [f"# name: {polar_set.name}"]
    if polar_set.source:
        lines.append(f"# source: {polar_set.source}")
    for note in first.notes:
        key, sep, value = note.partition(":")
        if sep and key.strip().lower() in _NOTE_KEYS:
            lines.append(f"# {key.strip().lower()}: {value.strip()}")
        else:
            lines.append(f"# note: {note}")
    if polar_set.default_reynolds is not None:
        lines.append(f"# reynolds: {polar_set.default_reynolds!r}")
    if first.mach.size == 1:
        lines.append(f"# mach: {first.reference_mach!r}")
    lines.append(f"# compressibility: {first.compressibility}")
    if first.thickness is not None or needs_incidence(first.compressibility):
        lines.append(f"# thickness: {NO_THICKNESS if first.thickness is None else repr(first.thickness)}")
    lines.append("alpha_deg," + ("reynolds," if several else "") + "mach,cl,cd")
    for polar in polar_set.polars:
        re_cell = f"{polar.reynolds!r}," if several else ""
        for j, m in enumerate(polar.mach):
            for i, a in enumerate(polar.alpha):
                lines.append(
                    f"{_alpha_text(a)},{re_cell}{float(m)!r},"
                    f"{float(polar.cl[j, i])!r},{float(polar.cd[j, i])!r}"
                )
    return "\n".join(lines) + "\n"


def looks_like_csv(text: str) -> bool:
    """True when the first line of text that is not blank or a comment starts with alpha_deg."""
    for raw in text.splitlines():
        stripped = raw.strip()
        if not stripped or stripped.startswith("#"):
            continue
        first = next(csv.reader([stripped]))[0].strip().lower()
        return first == "alpha_deg"
    return False


def sniff(raw: bytes) -> bool:
    """The format registry's test (helicalc.airfoil.readers): raw file bytes look like a
    native CSV polar."""
    return looks_like_csv(raw.decode("utf-8", errors="replace"))
