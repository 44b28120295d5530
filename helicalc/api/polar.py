"""Section polars as questions: a polar's coefficients against incidence at one Mach and
Reynolds number (``polar_curve``), the table at a Reynolds number (``table_at``) and what
writing a table as C81 changes (``c81_change``). The readers and tables are helicalc.airfoil;
nothing here prints: the warnings are returned, one line each.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


def load_polar(reference: str, base: Path | None = None):
    """The PolarSet of a bundled polar's name or a polar file (relative to base, default the
    working directory). Raises PolarFileError."""
    from helicalc.airfoil.library import load_polar_set

    return load_polar_set(reference, Path.cwd() if base is None else base)


def table_at(polar_set, reynolds: float | None) -> tuple:
    """(the TablePolar at reynolds (None: the set's default), the warnings: a Reynolds number
    outside the tabulated ones or ignored)."""
    from helicalc.airfoil.reynolds import polar_for_reynolds, reynolds_warning

    warnings = []
    if reynolds is not None:
        warning = reynolds_warning(polar_set, reynolds)
        if warning:
            warnings.append(warning)
    return polar_for_reynolds(polar_set, reynolds), warnings


@dataclass
class PolarCurve:
    """A polar at one Mach number: rows (alpha_deg [deg], cl, cd, cl_over_cd), the set, the
    table read, the Mach number used and the warnings."""

    rows: list[dict]
    polar_set: object
    table: object
    mach: float
    warnings: list[str] = field(default_factory=list)


def polar_curve(reference: str, alpha_deg, mach: float | None = None, reynolds: float | None = None,
                base: Path | None = None) -> PolarCurve:
    """C_L, C_D and C_L/C_D of a polar at the incidences alpha_deg [deg], at mach [-] (default:
    the table's own, or its lowest for a multi-Mach table) and reynolds (default: the set's
    default table)."""
    import numpy as np

    from helicalc.airfoil.polar import mach_warning

    polar_set = load_polar(reference, base)
    table, warnings = table_at(polar_set, reynolds)
    if mach is None:
        mach = table.reference_mach if table.mach.size == 1 else float(table.mach[0])
    warning = mach_warning(table, mach)
    if warning:
        warnings.append(warning)
    a = np.radians(np.asarray(alpha_deg, dtype=float))
    cl, cd = table.coefficients(a, np.full(a.shape, mach))
    rows = []
    for alpha, cl_i, cd_i in zip(alpha_deg, cl, cd):
        ratio = float(cl_i) / float(cd_i) if cd_i != 0 else None
        rows.append({"alpha_deg": alpha, "cl": float(cl_i), "cd": float(cd_i), "cl_over_cd": ratio})
    return PolarCurve(rows, polar_set, table, mach, warnings)


def c81_change(table, c81) -> tuple[float, float]:
    """The largest change [-] of C_L and of C_D at the table's incidences and Mach numbers when
    the table is written as the C81 table c81 (subsampled to C81's incidences)."""
    import numpy as np

    from helicalc.airfoil.c81 import c81_to_polar

    back = c81_to_polar(c81)
    worst = [0.0, 0.0]
    for m in table.mach:
        m_arr = np.full(table.alpha.shape, m)
        for k, (orig, new) in enumerate(zip(table.coefficients(table.alpha, m_arr),
                                            back.coefficients(table.alpha, m_arr))):
            worst[k] = max(worst[k], float(np.max(np.abs(orig - new))))
    return worst[0], worst[1]
