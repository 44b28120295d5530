"""TOML polars: the native CSV form's keys, with the columns as arrays.

Single-Mach form::

    name = "NACA 0012"
    source = "where the numbers come from"
    reynolds = 6e6
    mach = 0.15                      # Mach number of the measurement [-]
    symmetric = true                 # mirror a symmetric section's data
    compressibility = "prandtl-glauert"   # or "karman-tsien", "none", "compressible-stall"
    thickness = 0.12                 # t/c [-] or "none" (needed by "compressible-stall")
    alpha_deg = [-4.04, -2.14, 2.05, 4.04]
    cl = [-0.4417, -0.2385, 0.2125, 0.4316]
    cd = [0.00871, 0.0080, 0.00816, 0.00823]
    cm = [...]                       # optional: checked for length, then ignored
    notes = ["...", "..."]           # optional: kept in TablePolar.notes

Mach-dependent form: the same top-level keys except mach, alpha_deg, cl, cd
(and compressibility, which is "none" for a multi-Mach table), and one
``[[table]]`` per Mach number, each with its own incidences::

    name = "SYNTHETIC"
    [[table]]
    mach = 0.3
    alpha_deg = [-4.0, 0.0, 4.0]
    cl = [-0.45, 0.0, 0.45]
    cd = [0.009, 0.008, 0.009]

    [[table]]
    mach = 0.5
    ...

Keys other than these are errors (a misspelt key would otherwise be lost).
Units: alpha_deg [deg]; everything else [-]. Each table's incidences must
increase strictly: inside (-90, 90) deg they are extended to 360 deg by
Viterna & Corrigan (table.build_table); a table already spanning
-180..180 deg (every Mach row) is used as it is.
"""

from __future__ import annotations

import itertools
import math
import re
import tomllib
from pathlib import Path

import numpy as np

from helicalc.airfoil.corrections import COMPRESSIBILITY_MODELS
from helicalc.airfoil.polar import TablePolar, needs_incidence
from helicalc.airfoil.table import PolarFileError, build_table, check_value, check_values, sorted_unique

_META_KEYS = ("name", "source", "reynolds", "symmetric", "compressibility", "thickness", "notes")
_ROW_KEYS = ("mach", "alpha_deg", "cl", "cd", "cm")
_TOP_KEYS = _META_KEYS + _ROW_KEYS + ("table",)
_KEY_LINE = re.compile(r"""^\s*("[^"]*"|'[^']*'|[A-Za-z0-9_\-]+)\s*=""")
_TABLE_HEADER = re.compile(r"^\s*\[\[\s*table\s*\]\]")
_OTHER_HEADER = re.compile(r"^\s*\[")


class _Locations:
    """Line numbers of keys and of array elements, by (table index or None, key)."""

    def __init__(self, text: str):
        self.keys: dict[tuple, int] = {}
        self.elements: dict[tuple, list[int]] = {}
        lines = text.splitlines()
        section = None  # None: top level; int: index of [[table]]; "other"
        tables = -1
        i = 0
        while i < len(lines):
            line = lines[i]
            if _TABLE_HEADER.match(line):
                tables += 1
                section = tables
                self.keys.setdefault((section, "[[table]]"), i + 1)
                i += 1
                continue
            if _OTHER_HEADER.match(line):
                section = "other"
                i += 1
                continue
            match = _KEY_LINE.match(line)
            if match:
                key = match.group(1).strip("\"'")
                self.keys[(section, key)] = i + 1
                rest = line[match.end() :]
                if rest.lstrip().startswith("["):
                    starts, i = self._array(lines, i, match.end() + rest.index("["))
                    self.elements[(section, key)] = starts
                    continue
            i += 1

    @staticmethod
    def _array(lines, i, column):
        """Start lines of the elements of the array opening at lines[i][column]; next line index."""
        starts = []
        depth = 0
        expecting = False
        quote = None
        while i < len(lines):
            line = lines[i]
            k = column
            while k < len(line):
                ch = line[k]
                if quote:
                    if ch == "\\" and quote == '"':
                        k += 2
                        continue
                    if ch == quote:
                        quote = None
                elif ch == "#":
                    break
                elif ch == "[":
                    depth += 1
                    if depth == 1:
                        expecting = True
                    elif depth == 2 and expecting:
                        starts.append(i + 1)
                        expecting = False
                elif ch == "]":
                    depth -= 1
                    if depth == 0:
                        return starts, i + 1
                elif ch == ",":
                    if depth == 1:
                        expecting = True
                elif not ch.isspace():
                    if depth == 1 and expecting:
                        starts.append(i + 1)
                        expecting = False
                    if ch in "\"'":
                        quote = ch
                k += 1
            i += 1
            column = 0
        return starts, i

    def key(self, section, key):
        return self.keys.get((section, key)) or self.keys.get((section, "[[table]]"))

    def element(self, section, key, index):
        starts = self.elements.get((section, key), [])
        return starts[index] if index < len(starts) else self.key(section, key)


def looks_like_toml(text: str) -> bool:
    """True when text parses as TOML with polar keys (a dotted key nested too deeply for any
    polar, helicalc.config.errors.deep_dotted_key, is not parsed: tomllib's time grows with
    the square of its depth)."""
    from helicalc.config.errors import deep_dotted_key

    if deep_dotted_key(text) is not None:
        return False
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return False
    return "alpha_deg" in data or "table" in data


def sniff(raw: bytes) -> bool:
    """The format registry's test (helicalc.airfoil.readers): looks_like_toml on a file's raw
    bytes, decoded as UTF-8 (undecodable bytes replaced)."""
    return looks_like_toml(raw.decode("utf-8", errors="replace"))


def _decode_error(path, text: str, exc: tomllib.TOMLDecodeError) -> PolarFileError:
    message = str(exc)
    match = re.search(r"\(at line (\d+), column \d+\)", message)
    line = int(match.group(1)) if match else getattr(exc, "lineno", None)
    message = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", message)
    if "end of document" in str(exc):
        line = len(text.splitlines()) or None
        message += " at the end of the file (truncated file?)"
    return PolarFileError(path, line, f"invalid TOML: {message}")


def _number(path, where, section, key, value, minimum=None):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PolarFileError(
            path, where.key(section, key), f"'{key}' must be a number, got {value!r}"
        )
    value = float(value)
    if not math.isfinite(value) or (minimum is not None and value < minimum):
        bound = f" >= {minimum:g}" if minimum is not None else ""
        raise PolarFileError(
            path, where.key(section, key), f"'{key}' must be a finite number{bound}"
        )
    return value


def _array(path, where, section, key, value):
    line = where.key(section, key)
    if not isinstance(value, list):
        raise PolarFileError(path, line, f"'{key}' must be an array of numbers")
    out = []
    for k, item in enumerate(value):
        if isinstance(item, bool) or not isinstance(item, (int, float)):
            raise PolarFileError(
                path,
                where.element(section, key, k),
                f"'{key}' element {k + 1} is not a number: {item!r}",
            )
        if not math.isfinite(item):
            raise PolarFileError(
                path,
                where.element(section, key, k),
                f"'{key}' element {k + 1} is not finite: {item!r}",
            )
        out.append(float(item))
    return np.array(out)


def _row(path, where, section, table: dict, allowed):
    label = "top level" if section is None else f"[[table]] {section + 1}"
    for key in table:
        if key not in allowed:
            raise PolarFileError(
                path,
                where.key(section, key),
                f"unknown key '{key}' at {label} (allowed: {', '.join(allowed)})",
            )
    for key in ("alpha_deg", "cl", "cd"):
        if key not in table:
            raise PolarFileError(
                path, where.key(section, "[[table]]"), f"missing '{key}' at {label}"
            )
    alpha = _array(path, where, section, "alpha_deg", table["alpha_deg"])
    cl = _array(path, where, section, "cl", table["cl"])
    cd = _array(path, where, section, "cd", table["cd"])
    checks = [("cl", cl), ("cd", cd)]
    if "cm" in table:
        checks.append(("cm", _array(path, where, section, "cm", table["cm"])))
    for key, values in checks:
        if values.size != alpha.size:
            raise PolarFileError(
                path,
                where.key(section, key),
                f"'{key}' has {values.size} values, alpha_deg has {alpha.size}",
            )
    if alpha.size < 2:
        raise PolarFileError(
            path, where.key(section, "alpha_deg"), "a polar needs at least two incidences"
        )
    step = np.diff(alpha)
    if np.any(step <= 0):
        k = int(np.flatnonzero(step <= 0)[0]) + 1
        raise PolarFileError(
            path,
            where.element(section, "alpha_deg", k),
            f"alpha_deg {alpha[k]:g} after {alpha[k - 1]:g}: alpha_deg must increase strictly",
        )
    full = np.isclose(alpha[0], -180.0) and np.isclose(alpha[-1], 180.0)
    if not full and (alpha[0] <= -90 or alpha[-1] >= 90):
        k = 0 if alpha[0] <= -90 else alpha.size - 1
        raise PolarFileError(
            path,
            where.element(section, "alpha_deg", k),
            "alpha_deg must lie inside (-90, 90), or span -180..180 exactly",
        )
    for key, values in checks:
        lines = [where.element(section, key, k) for k in range(values.size)]
        check_values(path, lines, key, values)
    mach = _number(path, where, section, "mach", table.get("mach", 0.0), minimum=0.0)
    check_value(path, where.key(section, "mach"), "mach", mach)
    return mach, alpha, cl, cd, full


def read_toml_polar(path) -> TablePolar:
    """Read a TOML polar (format in the module docstring)."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise PolarFileError(path, None, f"cannot read polar file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise PolarFileError(path, None, "a TOML file must be UTF-8 text") from None
    from helicalc.config.errors import MAX_KEY_PARTS, deep_dotted_key

    deep = deep_dotted_key(text)
    if deep is not None:
        parts, line, table = deep
        raise PolarFileError(path, line, f"{table}: a dotted key nested too deeply ({parts} parts; at most "
                             f"{MAX_KEY_PARTS}: a polar needs two)")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _decode_error(path, text, exc) from None
    where = _Locations(text)
    for key in data:
        if key not in _TOP_KEYS:
            raise PolarFileError(
                path, where.key(None, key), f"unknown key '{key}' (allowed: {', '.join(_TOP_KEYS)})"
            )
    if "table" in data:
        clash = [k for k in _ROW_KEYS if k in data]
        if clash:
            raise PolarFileError(
                path,
                where.key(None, clash[0]),
                f"'{clash[0]}' belongs in each [[table]], not at the top level",
            )
        tables = data["table"]
        if (
            not isinstance(tables, list)
            or not all(isinstance(t, dict) for t in tables)
            or not tables
        ):
            raise PolarFileError(
                path, where.key(None, "table"), "'table' must be an array of tables ([[table]])"
            )
        for k, t in enumerate(tables):
            if "mach" not in t:
                raise PolarFileError(
                    path, where.key(k, "[[table]]"), f"missing 'mach' in [[table]] {k + 1}"
                )
        rows = [_row(path, where, k, t, _ROW_KEYS) for k, t in enumerate(tables)]
    else:
        rows = [_row(path, where, None, data, _ROW_KEYS + _META_KEYS)]
    order = sorted(range(len(rows)), key=lambda k: rows[k][0])
    for a, b in itertools.pairwise(order):
        if rows[a][0] == rows[b][0]:
            section = b if "table" in data else None
            raise PolarFileError(
                path, where.key(section, "mach"), f"Mach {rows[b][0]:g} appears twice"
            )
    rows = [rows[k] for k in order]

    name = data.get("name", path.stem)
    source = data.get("source", "")
    for key, value in (("name", name), ("source", source)):
        if not isinstance(value, str):
            raise PolarFileError(path, where.key(None, key), f"'{key}' must be a string")
    reynolds = data.get("reynolds")
    if reynolds is not None:
        reynolds = _number(path, where, None, "reynolds", reynolds, minimum=0.0)
        check_value(path, where.key(None, "reynolds"), "reynolds", reynolds)
    symmetric = data.get("symmetric", False)
    if not isinstance(symmetric, bool):
        raise PolarFileError(
            path, where.key(None, "symmetric"), "'symmetric' must be true or false"
        )
    compressibility = data.get("compressibility", "prandtl-glauert")
    if compressibility not in COMPRESSIBILITY_MODELS:
        raise PolarFileError(
            path,
            where.key(None, "compressibility"),
            f"'compressibility' must be one of {', '.join(COMPRESSIBILITY_MODELS)}",
        )
    thickness = data.get("thickness")
    if thickness == "none":
        thickness = None
    elif thickness is not None:
        thickness = check_value(path, where.key(None, "thickness"), "thickness",
                                _number(path, where, None, "thickness", thickness, minimum=0.0))
    elif needs_incidence(compressibility) and len(rows) == 1:
        raise PolarFileError(path, where.key(None, "compressibility"), f"'compressibility = "
                             f"\"{compressibility}\"' needs the section thickness: thickness = t/c "
                             "(e.g. 0.12) or \"none\"")
    notes = data.get("notes", [])
    if isinstance(notes, str):
        notes = [notes]
    if not isinstance(notes, list) or not all(isinstance(n, str) for n in notes):
        raise PolarFileError(
            path, where.key(None, "notes"), "'notes' must be a string or an array of strings"
        )

    mach_values = np.array([r[0] for r in rows])
    fulls = {r[4] for r in rows}
    if fulls == {False}:
        polar = build_table(
            [r[1] for r in rows],
            [r[2] for r in rows],
            [r[3] for r in rows],
            mach_values,
            symmetric=symmetric,
            compressibility=compressibility,
            reynolds=reynolds,
            name=name,
            source=source,
            thickness=thickness,
            path=path,
        )
        return TablePolar(
            alpha=polar.alpha,
            mach=polar.mach,
            cl=polar.cl,
            cd=polar.cd,
            compressibility=polar.compressibility,
            reference_mach=polar.reference_mach,
            reynolds=reynolds,
            name=name,
            source=source,
            notes=tuple(notes),
            thickness=thickness,
        )
    if fulls != {True}:
        raise PolarFileError(
            path, where.key(None, "table"), "every [[table]] must span -180..180 deg, or none may"
        )
    if symmetric:
        raise PolarFileError(
            path,
            where.key(None, "symmetric"),
            "'symmetric' applies to measured ranges, not to -180..180 tables",
        )
    grid = sorted_unique(np.concatenate([r[1] for r in rows]))
    single = mach_values.size == 1
    return TablePolar(
        alpha=np.radians(grid),
        mach=mach_values,
        cl=np.stack([np.interp(grid, r[1], r[2]) for r in rows]),
        cd=np.stack([np.interp(grid, r[1], r[3]) for r in rows]),
        compressibility=compressibility if single else "none",
        reference_mach=float(mach_values[0]) if single else 0.0,
        reynolds=reynolds,
        name=name,
        source=source,
        notes=tuple(notes),
        thickness=thickness,
    )
