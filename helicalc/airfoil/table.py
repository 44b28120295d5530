"""What every polar-file reader shares: PolarFileError, the limits every value of a polar
file must meet (LIMITS, check_value, check_values), and build_table, which turns the
measured rows of a file (per Mach number) into a TablePolar over -180 to 180 deg.

The format modules (csv_polar, c81, xfoil, toml_polar) import this module and
nothing else of the readers; helicalc.airfoil.readers chooses among them.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from helicalc.airfoil.corrections import extend_360, symmetrize
from helicalc.airfoil.polar import TablePolar

FULL_TOL = 1e-9  # [rad] a row from -180 to 180 deg within this is a full circle
MERGE_TOL = 1e-9  # [rad] incidences of the union grid closer than this are one


# C0 and C1 control characters (and DEL): never echoed raw to a terminal
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def sorted_unique(values) -> np.ndarray:
    """The distinct values of a finite array, sorted: np.unique without the masked-array check
    that imports numpy.ma (about 9 ms of a cold start that reads one polar file)."""
    ordered = np.sort(np.asarray(values).ravel())
    keep = np.ones(ordered.size, dtype=bool)
    np.not_equal(ordered[1:], ordered[:-1], out=keep[1:])
    return ordered[keep]


def printable(text) -> str:
    """str(text) with every control character (C0, DEL, C1: terminal escape codes, bells,
    carriage returns, newlines) written as a visible escape (\\x1b, \\n, ...), so that a
    name or value taken from input can be echoed in a one-line message safely."""
    text = str(text)
    if not _CONTROL.search(text):
        return text
    return _CONTROL.sub(lambda m: repr(m.group())[1:-1], text)


class PolarFileError(ValueError):
    """A polar file that cannot be read: path, line (1-based, or None) and what is wrong.
    The formatted message has control characters escaped (printable)."""

    def __init__(self, path, line, message):
        self.path = Path(path)
        self.line = line
        self.message = message
        where = printable(self.path) + (f":{line}" if line else "")
        super().__init__(f"{where}: {printable(message)}")

    def __reduce__(self):  # picklable (a batch's worker processes send it back)
        return type(self), (self.path, self.line, self.message)


# The limits of every value a polar file gives, for every reader (CSV, C81, XFOIL, TOML):
# key: (lowest, highest, lowest included, highest included, why). C_L and C_M beyond +-5
# and C_D beyond 5 belong to no section (a flat plate normal to the flow has C_D about 2;
# high-lift systems reach C_L 4); a negative drag would give rotor power from nothing; the
# tables end at Mach 1 (a rotor is refused from tip Mach 1, helicalc.config.build); Reynolds
# numbers of sections lie far below 1e10.
LIMITS = {
    "alpha_deg": (-180.0, 180.0, True, True, ""),
    "mach": (0.0, 1.0, True, True, ": section tables end at M 1 (C81 decks often tabulate M 1.0; rotors are refused "
             "from tip Mach 1)"),
    "reynolds": (0.0, 1e10, False, True, ""),
    "cl": (-5.0, 5.0, True, True, ": no section has a lift coefficient beyond 5"),
    "cd": (0.0, 5.0, True, True, ": a negative drag would give a rotor power from nothing, "
           "and none is above 5"),
    "cm": (-5.0, 5.0, True, True, ""),
    "thickness": (0.01, 0.5, True, True, " (the section's t/c)"),
}


def limit_text(key: str) -> str:
    """'>= lo and <= hi' (or > / <) of LIMITS[key], for messages and docs."""
    lo, hi, lo_in, hi_in, _ = LIMITS[key]
    return f"{'>=' if lo_in else '>'} {lo:g} and {'<=' if hi_in else '<'} {hi:g}"


def _inside(key, values):
    lo, hi, lo_in, hi_in, _ = LIMITS[key]
    values = np.asarray(values, dtype=float)
    ok = (values >= lo) if lo_in else (values > lo)
    return ok & ((values <= hi) if hi_in else (values < hi)) & np.isfinite(values)


def check_value(path, line, key: str, value) -> float:
    """value as a float when it lies within LIMITS[key], else PolarFileError at path:line
    naming the key, the limits and the value."""
    return float(check_values(path, [line], key, [value])[0])


def check_values(path, lines, key: str, values, label: str = "") -> np.ndarray:
    """values (an array) when all lie within LIMITS[key], else PolarFileError at the line
    (lines: one per value, or None) of the first one outside; label prefixes the message
    ("Mach 0.3: ", "CL table: ")."""
    values = np.asarray(values, dtype=float)
    bad = np.flatnonzero(~_inside(key, values))
    if bad.size:
        k = int(bad[0])
        line = None if lines is None else lines[min(k, len(lines) - 1)]
        value = float(values.reshape(-1)[k])
        shown = f"{value:g}" if math.isfinite(value) else str(value)
        raise PolarFileError(path, None if line is None else int(line),
                             f"{label}'{key}' must be {limit_text(key)} (got {shown}){LIMITS[key][4]}")
    return values


def build_table(
    alpha_deg_by_mach,
    cl_by_mach,
    cd_by_mach,
    mach_values,
    *,
    symmetric=False,
    compressibility="prandtl-glauert",
    reynolds=None,
    name="table",
    source="",
    thickness=None,
    path=None,
):
    """TablePolar from measured rows per Mach number: alpha [deg], cl [-], cd [-] per row,
    mach_values [-] (ascending), reynolds [-] or None, thickness t/c [-] or None.

    Every value is checked against LIMITS (PolarFileError naming path, when given; the
    readers check them first with their line numbers, this is the net under them).

    Each Mach row is symmetrised if asked (corrections.symmetrize), extended to
    360 deg by Viterna & Corrigan (1982) (corrections.extend_360) unless it
    already spans -180 to 180 deg (then it is used as it is), and all rows are
    put on one common incidence grid [rad] (the union of their grids,
    incidences closer than MERGE_TOL = 1e-9 rad merged, so that no incidence
    appears twice) by linear interpolation. A single-Mach table takes
    compressibility referred to its own Mach number; a multi-Mach table takes
    "none".
    """
    where = path if path is not None else name
    for key, groups in (("alpha_deg", alpha_deg_by_mach), ("cl", cl_by_mach), ("cd", cd_by_mach)):
        for values in groups:
            check_values(where, None, key, values)
    check_values(where, None, "mach", mach_values)
    if reynolds is not None:
        check_value(where, None, "reynolds", reynolds)
    if thickness is not None:
        check_value(where, None, "thickness", thickness)
    rows = []
    for alpha_deg, cl, cd in zip(alpha_deg_by_mach, cl_by_mach, cd_by_mach):
        a = np.radians(np.asarray(alpha_deg, dtype=float))
        cl = np.asarray(cl, dtype=float)
        cd = np.asarray(cd, dtype=float)
        if symmetric:
            a, cl, cd = symmetrize(a, cl, cd)
        if a[0] <= -np.pi + FULL_TOL and a[-1] >= np.pi - FULL_TOL:
            a = a.copy()
            a[0], a[-1] = -np.pi, np.pi
            rows.append((a, cl, cd))
        else:
            rows.append(extend_360(a, cl, cd))
    grid = sorted_unique(np.concatenate([r[0] for r in rows]))
    # the rows' own grids can hold the same incidence a few ulp apart (each Viterna ramp
    # computes it its own way): one point of the union stands for both
    grid = grid[np.concatenate([[True], np.diff(grid) > MERGE_TOL])]
    grid[0], grid[-1] = -np.pi, np.pi
    cl_table = np.stack([np.interp(grid, r[0], r[1]) for r in rows])
    cd_table = np.stack([np.interp(grid, r[0], r[2]) for r in rows])
    return TablePolar(
        alpha=grid,
        mach=np.asarray(mach_values, dtype=float),
        cl=cl_table,
        cd=cd_table,
        compressibility=compressibility if len(mach_values) == 1 else "none",
        reference_mach=float(mach_values[0]) if len(mach_values) == 1 else 0.0,
        reynolds=reynolds,
        name=name,
        source=source,
        thickness=thickness,
    )
