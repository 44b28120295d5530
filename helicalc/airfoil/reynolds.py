"""Polars at several Reynolds numbers: a PolarSet, and the table for one Reynolds number.

A PolarSet holds one TablePolar per tabulated Reynolds number (ascending),
each covering -180 to 180 deg and one or more Mach numbers as usual. It comes
from a native CSV file with a ``reynolds`` column (readers.read_csv_polar_set),
from several polar files of one section at different Reynolds numbers
(readers.read_polar_set([...])), or from any single polar file (a set of one).

polar_for_reynolds(polar_set, reynolds) gives the TablePolar at one Reynolds
number:

- "interpolate" (default): linear in log10(Re) between the two tabulated
  Reynolds numbers either side, point by point on the union of their
  incidence grids (a tabulated Reynolds number gives its own table back);
- "nearest": the tabulated table nearest in log10(Re);
- outside the tabulated range the end table is used as it is (held, as the
  Mach dimension is); reynolds_warning says so, for the caller to print.

Interpolating between tables whose stall angles differ gives a blend (two
gentler breaks rather than one moved break): the tables say nothing about the
Reynolds numbers between them, so that is what any interpolation gives.

ReynoldsPolar(polar_set) is a polar whose Reynolds number is given per
element: coefficients(alpha, mach, reynolds) blends, element by element, the
two tables either side of each element's Reynolds number, linearly in
log10(Re) and held at the end tables outside the range; at every element it
equals polar_for_reynolds(polar_set, re).coefficients(alpha, mach) (the
blend of two piecewise-linear tables on the union of their grids is the
blend of their interpolations), to round-off.

A single polar file (no Reynolds dimension) is a set of one: its table is
used at every Reynolds number, and reynolds_warning says that Re is ignored
when the asked Reynolds number differs from the table's by more than
REYNOLDS_TOLERANCE (a factor).

The section Reynolds number of a rotor station is rho V c / mu;
air_viscosity gives mu from Sutherland's law.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from helicalc.airfoil.compressibility import COMPRESSIBILITY, StallPoints
from helicalc.airfoil.polar import TablePolar, needs_incidence, wrap_angle
from helicalc.airfoil.table import sorted_unique

REYNOLDS_METHODS = ("interpolate", "nearest")
REYNOLDS_TOLERANCE = 3.0  # [-] a table's Re within this factor of the asked one is used without comment

# Sutherland's law for air (F. M. White, Viscous Fluid Flow, 3rd ed., Table 1-2)
_MU_REF = 1.716e-5  # [Pa s] at T_REF
_T_REF = 273.15  # [K]
_SUTHERLAND_S = 110.4  # [K]


def air_viscosity(temperature):
    """Dynamic viscosity of air [Pa s] at temperature [K] (Sutherland's law)."""
    t = np.asarray(temperature, dtype=float)
    mu = _MU_REF * (t / _T_REF) ** 1.5 * (_T_REF + _SUTHERLAND_S) / (t + _SUTHERLAND_S)
    return float(mu) if mu.ndim == 0 else mu


def reynolds_number(density, speed, chord, temperature):
    """Section Reynolds number rho V c / mu [-] (density [kg/m^3], speed [m/s], chord [m],
    temperature [K] for mu by Sutherland's law)."""
    mu = air_viscosity(temperature)
    result = np.asarray(density, dtype=float) * np.asarray(speed, dtype=float) * chord / mu
    return float(result) if np.ndim(result) == 0 else result


@dataclass(frozen=True)
class PolarSet:
    """Tables of one section at several Reynolds numbers.

    polars: TablePolars with strictly ascending, positive ``reynolds``
    (a single table may have reynolds None: a set of one, Re unknown);
    default_reynolds [-]: the Reynolds number used when none is asked
    (the file's ``# reynolds:`` line; else the first table's);
    name and source as the files say.
    """

    polars: tuple[TablePolar, ...]
    default_reynolds: float | None = None
    name: str = "table"
    source: str = ""

    def __post_init__(self):
        polars = tuple(self.polars)
        if not polars:
            raise ValueError("a PolarSet needs at least one table")
        if len(polars) > 1:
            values = [p.reynolds for p in polars]
            if any(v is None or not (math.isfinite(v) and v > 0) for v in values):
                raise ValueError("every table of a PolarSet needs a Reynolds number > 0")
            if any(b <= a for a, b in itertools.pairwise(values)):
                raise ValueError("the tables' Reynolds numbers must increase strictly")
        object.__setattr__(self, "polars", polars)
        if self.default_reynolds is None:
            object.__setattr__(self, "default_reynolds", polars[0].reynolds)

    @classmethod
    def of(cls, polar: TablePolar) -> PolarSet:
        """A set of one table, at the table's own Reynolds number [-] (or None)."""
        return cls((polar,), polar.reynolds, polar.name, polar.source)

    @property
    def reynolds_numbers(self) -> tuple[float | None, ...]:
        """The tabulated Reynolds numbers [-], ascending (None for a set of one without Re)."""
        return tuple(p.reynolds for p in self.polars)

    def reynolds_range(self) -> tuple[float | None, float | None]:
        """Lowest and highest tabulated Reynolds number [-]."""
        return self.polars[0].reynolds, self.polars[-1].reynolds

    def mach_range(self) -> tuple[float, float]:
        """Lowest and highest tabulated Mach number [-] over all tables."""
        return (
            min(p.mach_range()[0] for p in self.polars),
            max(p.mach_range()[1] for p in self.polars),
        )

    def default(self) -> TablePolar:
        """The table at default_reynolds [-] (interpolated in log10(Re) if it lies between
        tables, as polar_for_reynolds)."""
        return polar_for_reynolds(self, self.default_reynolds)


def _as_set(polars) -> PolarSet:
    if isinstance(polars, PolarSet):
        return polars
    if isinstance(polars, TablePolar):
        return PolarSet.of(polars)
    if isinstance(polars, ReynoldsPolar):
        return polars.polar_set
    raise TypeError("expected a PolarSet, a ReynoldsPolar or a TablePolar")


def reynolds_warning(polars, reynolds) -> str | None:
    """What a caller should tell the user about using polars (PolarSet, ReynoldsPolar or
    TablePolar) at reynolds [-] (a number, or an array of the elements' Reynolds numbers),
    or None: Re outside the tabulated range (end table held), or Re ignored (one table, at
    a Reynolds number more than REYNOLDS_TOLERANCE away or unknown)."""
    polar_set = _as_set(polars)
    if reynolds is None:
        return None
    if np.ndim(reynolds) == 0:
        re_lo = re_hi = float(reynolds)
    else:
        values = np.asarray(reynolds, dtype=float)
        if values.size == 0:
            return None
        re_lo, re_hi = float(np.min(values)), float(np.max(values))
    asked = f"Re = {re_lo:.3g}" if re_lo == re_hi else f"Re = {re_lo:.3g} to {re_hi:.3g}"
    lo, hi = polar_set.reynolds_range()
    if len(polar_set.polars) == 1:
        if lo is None:
            return f"{polar_set.name}: the polar has no Reynolds number; {asked} is ignored"
        if not (lo / REYNOLDS_TOLERANCE <= re_lo and re_hi <= lo * REYNOLDS_TOLERANCE):
            return (
                f"{polar_set.name}: the polar is for Re = {lo:.3g} only; "
                f"{asked} is ignored (its numbers are used as they are)"
            )
        return None
    if re_lo < lo or re_hi > hi:
        if re_lo == re_hi:
            end = lo if re_lo < lo else hi
            held = f"the table at Re = {end:.3g} is used as it is"
        else:
            held = "the end tables are used as they are there"
        return f"{polar_set.name}: {asked} is outside the tabulated {lo:.3g} to {hi:.3g}; {held}"
    return None


def _blend(lo: TablePolar, hi: TablePolar, weight: float, reynolds: float) -> TablePolar:
    """(1 - weight) lo + weight hi on the union of their incidence grids."""
    if not np.array_equal(lo.mach, hi.mach):
        raise ValueError(
            f"tables at Re {lo.reynolds:.3g} and {hi.reynolds:.3g} have different Mach numbers: "
            "cannot interpolate between them"
        )
    if (lo.compressibility, lo.reference_mach, lo.thickness) != (
        hi.compressibility, hi.reference_mach, hi.thickness
    ):
        raise ValueError(
            f"tables at Re {lo.reynolds:.3g} and {hi.reynolds:.3g} differ in compressibility"
        )
    grid = np.union1d(lo.alpha, hi.alpha)

    def on_grid(polar, values):
        return np.stack([np.interp(grid, polar.alpha, row) for row in values])

    cl = (1 - weight) * on_grid(lo, lo.cl) + weight * on_grid(hi, hi.cl)
    cd = (1 - weight) * on_grid(lo, lo.cd) + weight * on_grid(hi, hi.cd)
    note = (
        f"interpolated in log(Re) at Re = {reynolds:.4g} between the tables at "
        f"{lo.reynolds:.4g} and {hi.reynolds:.4g} (weight {weight:.3f} on the second)"
    )
    return replace(
        lo,
        alpha=grid,
        cl=cl,
        cd=cd,
        reynolds=float(reynolds),
        notes=tuple(lo.notes) + (note,),
    )


def polar_for_reynolds(polars, reynolds=None, method: str = "interpolate") -> TablePolar:
    """The TablePolar of polars (a PolarSet or a TablePolar) at Reynolds number reynolds [-].

    reynolds None means the set's default_reynolds. method "interpolate" (linear in
    log10(Re) between the tabulated tables either side) or "nearest" (in log10(Re)).
    Outside the tabulated range the end table is returned as it is; a single table is
    returned as it is whatever reynolds is (see reynolds_warning for both).
    """
    if method not in REYNOLDS_METHODS:
        raise ValueError(f"method must be one of {REYNOLDS_METHODS}")
    polar_set = _as_set(polars)
    if reynolds is None:
        reynolds = polar_set.default_reynolds
    tables = polar_set.polars
    if len(tables) == 1 or reynolds is None:
        return tables[0]
    re = float(reynolds)
    if not (math.isfinite(re) and re > 0):
        raise ValueError(f"the Reynolds number must be finite and > 0, got {reynolds!r}")
    log_re = np.log10([p.reynolds for p in tables])
    x = math.log10(re)
    if x <= log_re[0]:
        return tables[0]
    if x >= log_re[-1]:
        return tables[-1]
    k = int(np.searchsorted(log_re, x, side="right") - 1)
    if x == log_re[k]:
        return tables[k]
    weight = (x - log_re[k]) / (log_re[k + 1] - log_re[k])
    if method == "nearest":
        return tables[k + 1] if weight > 0.5 else tables[k]
    return _blend(tables[k], tables[k + 1], float(weight), re)


@dataclass(frozen=True, eq=False)
class ReynoldsPolar:
    """A polar with the Reynolds number per element: the tables of a PolarSet, blended
    linearly in log10(Re) at each element's Reynolds number (as polar_for_reynolds does for
    one Reynolds number), held at the end tables outside the tabulated range.

    polar_set: a PolarSet (a TablePolar is taken as a set of one). Every table must have
    the same Mach numbers, compressibility and reference Mach number (ValueError otherwise).
    It reads like a TablePolar where the rest of the code looks: name, source, notes,
    mach (the Mach grid [-]), compressibility, reference_mach [-], reynolds (None: no one
    Reynolds number), mach_range(); needs_reynolds is True.
    """

    polar_set: PolarSet
    needs_reynolds: ClassVar[bool] = True
    # precomputed at construction: the default table, and every table resampled on the
    # union of the tables' incidence grids (shape (tables, Mach numbers, grid))
    _default: TablePolar = field(init=False, repr=False)
    _grid: np.ndarray = field(init=False, repr=False)
    _cl: np.ndarray = field(init=False, repr=False)
    _cd: np.ndarray = field(init=False, repr=False)
    _log_re: np.ndarray | None = field(init=False, repr=False)
    _re_index: np.ndarray = field(init=False, repr=False)
    _alpha_index: np.ndarray = field(init=False, repr=False)
    _mach_index: np.ndarray = field(init=False, repr=False)
    _stall: StallPoints | None = field(init=False, repr=False)

    def __post_init__(self):
        polar_set = _as_set(self.polar_set)
        object.__setattr__(self, "polar_set", polar_set)
        tables = polar_set.polars
        first = tables[0]
        for table in tables[1:]:
            if not np.array_equal(table.mach, first.mach):
                raise ValueError(
                    f"{polar_set.name}: tables at Re {first.reynolds:.3g} and {table.reynolds:.3g} "
                    "have different Mach numbers: cannot interpolate between them"
                )
            if (table.compressibility, table.reference_mach, table.thickness) != (
                first.compressibility,
                first.reference_mach,
                first.thickness,
            ):
                raise ValueError(
                    f"{polar_set.name}: tables at Re {first.reynolds:.3g} and "
                    f"{table.reynolds:.3g} differ in compressibility"
                )
        grid = sorted_unique(np.concatenate([t.alpha for t in tables]))
        cl = np.stack([[np.interp(grid, t.alpha, row) for row in t.cl] for t in tables])
        cd = np.stack([[np.interp(grid, t.alpha, row) for row in t.cd] for t in tables])
        log_re = np.log10([t.reynolds for t in tables]) if len(tables) > 1 else None
        for key, value in (
            ("_default", polar_for_reynolds(polar_set)),
            ("_grid", grid),
            ("_cl", cl),
            ("_cd", cd),
            ("_log_re", log_re),
            ("_re_index", np.arange(len(tables), dtype=float)),
            ("_alpha_index", np.arange(grid.size, dtype=float)),
            ("_mach_index", np.arange(first.mach.size, dtype=float)),
            ("_stall", StallPoints.stack([t.stall for t in tables]) if first.mach.size == 1 else None),
        ):
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
            object.__setattr__(self, key, value)

    # -- what the rest of the code reads from a polar
    @property
    def name(self) -> str:
        """The section's name (the set's)."""
        return self.polar_set.name

    @property
    def source(self) -> str:
        """Where the numbers come from (the set's)."""
        return self.polar_set.source

    @property
    def notes(self) -> tuple[str, ...]:
        """The first table's notes (what is measured, computed, corrected, extrapolated)."""
        return self.polar_set.polars[0].notes

    @property
    def mach(self) -> np.ndarray:
        """The tabulated Mach numbers [-] (every table's: they are the same)."""
        return self.polar_set.polars[0].mach

    @property
    def compressibility(self) -> str:
        """The compressibility rule's name (every table's), applied to a single-Mach set."""
        return self.polar_set.polars[0].compressibility

    @property
    def reference_mach(self) -> float:
        """The Mach number [-] a single-Mach set's C_L is referred to."""
        return self.polar_set.polars[0].reference_mach

    @property
    def thickness(self) -> float | None:
        """The section's thickness t/c [-] (every table's), or None."""
        return self.polar_set.polars[0].thickness

    @property
    def reynolds(self) -> None:
        """None: the Reynolds number is given per element to coefficients()."""
        return None

    @property
    def default_reynolds(self) -> float | None:
        """The Reynolds number [-] used when coefficients() is given none (the set's)."""
        return self.polar_set.default_reynolds

    def mach_range(self) -> tuple[float, float]:
        """Lowest and highest tabulated Mach number [-]."""
        return self.polar_set.polars[0].mach_range()

    def reynolds_range(self) -> tuple[float | None, float | None]:
        """Lowest and highest tabulated Reynolds number [-] (None for a set of one without)."""
        return self.polar_set.reynolds_range()

    def coefficients(self, alpha, mach, reynolds=None):
        """(C_L [-], C_D [-]) at incidence alpha [rad], Mach number mach [-] and Reynolds
        number reynolds [-], element by element (arrays of one shape, or broadcastable).

        reynolds None: the table at the set's default Reynolds number. Else linear in
        log10(Re) between the two tables either side of each element's Re (held at the end
        tables outside the tabulated range, Re = 0 at the lowest; a negative or NaN Re gives
        NaN),
        linear in incidence and Mach number within each table (held at the end Mach rows),
        then the set's compressibility rule on C_L for a single-Mach set: at every element
        polar_for_reynolds(polar_set, re).coefficients(alpha, mach), to round-off. A set of
        one table ignores reynolds.
        """
        if reynolds is None or self._log_re is None:
            return self._default.coefficients(alpha, mach)
        a = wrap_angle(alpha)
        grid = self._grid
        with np.errstate(divide="ignore", invalid="ignore"):
            # position among the tables, k + w: interp holds the end tables (and -inf)
            re_pos = np.interp(np.log10(reynolds), self._log_re, self._re_index)
            k = np.clip(re_pos.astype(np.intp), 0, self._log_re.size - 2)
            # position on the incidence grid, i + f
            a_pos = np.interp(a, grid, self._alpha_index)
            i = np.clip(a_pos.astype(np.intp), 0, grid.size - 2)
        w = re_pos - k
        f = a_pos - i
        n_mach = self.mach.size
        if n_mach == 1 and needs_incidence(self.compressibility):
            return self._stall_coefficients(a, mach, k, w)
        if n_mach == 1:
            lo = k * grid.size + i  # flat index of (table k, incidence i)
            if lo.shape != f.shape:
                lo, f, w = np.broadcast_arrays(lo, f, w)
            rows = _Rows(lo, grid.size, f, w)
            cl, cd = rows.blend(self._cl), rows.blend(self._cd)
            if COMPRESSIBILITY[self.compressibility].active:
                cl = COMPRESSIBILITY[self.compressibility].lift(cl, mach, self.reference_mach)
            return cl, cd
        with np.errstate(invalid="ignore"):
            m_pos = np.interp(mach, self.mach, self._mach_index)
            j = np.clip(m_pos.astype(np.intp), 0, n_mach - 2)
        wm = m_pos - j
        lo = k * (n_mach * grid.size) + j * grid.size + i  # (table k, Mach row j, incidence i)
        lo, f, w, wm = np.broadcast_arrays(lo, f, w, wm)
        at_j = _Rows(lo, n_mach * grid.size, f, w)
        at_j1 = _Rows(lo + grid.size, n_mach * grid.size, f, w)
        out = []
        for values in (self._cl, self._cd):
            c_j = at_j.blend(values)
            out.append(c_j + wm * (at_j1.blend(values) - c_j))
        return out[0], out[1]


    def _stall_coefficients(self, a, mach, k, w):
        """The compressible-stall rule (helicalc.airfoil.compressibility.CompressibleStall)
        on a single-Mach set: each of the two tables either side of an element's Reynolds
        number read at its own stretched incidence (its own stall points), finished, then
        blended with weight w [-] on table k + 1. Between tabulated Reynolds numbers this is
        the blend of the two tables' results (polar_for_reynolds blends the tables first,
        whose stall points differ: the two agree at the tabulated Reynolds numbers)."""
        rule = COMPRESSIBILITY[self.compressibility]
        grid = self._grid
        a, k, w = np.broadcast_arrays(a, k, w)
        cl_flat, cd_flat = self._cl.reshape(-1), self._cd.reshape(-1)
        out = []
        for table in (k, k + 1):
            def read(x, table=table):
                with np.errstate(invalid="ignore"):
                    pos = np.interp(x, grid, self._alpha_index)
                # a NaN incidence (an element with no solution) reads row 0 and gives NaN
                i = np.clip(np.where(np.isfinite(pos), pos, 0.0).astype(np.intp), 0, grid.size - 2)
                f = pos - i
                lo = table * grid.size + i
                c0, d0 = cl_flat.take(lo), cd_flat.take(lo)
                return c0 + f * (cl_flat.take(lo + 1) - c0), d0 + f * (cd_flat.take(lo + 1) - d0)

            out.append(rule.coefficients(read, a, mach, self.reference_mach, self._stall.take(table),
                                         self.thickness))
        (cl_k, cd_k), (cl_k1, cd_k1) = out
        return cl_k + w * (cl_k1 - cl_k), cd_k + w * (cd_k1 - cd_k)


class _Rows:
    """Linear interpolation in incidence then in log10(Re) between two tables, by flat
    indices into a (tables, Mach rows, incidences) array: lo, lo + 1 in table k and
    lo + next_table, lo + next_table + 1 in table k + 1; incidence fraction f, Reynolds
    weight w (on table k + 1). The indices are made once for C_L and C_D."""

    __slots__ = ("idx", "f", "w", "one_minus_w")

    def __init__(self, lo, next_table, f, w):
        self.idx = (lo, lo + 1, lo + next_table, lo + (next_table + 1))
        self.f = f
        self.w = w
        self.one_minus_w = 1 - w

    def blend(self, table):
        """(1 - w) c_k + w c_k+1 [-], each c = c0 + f (c1 - c0) of its table row."""
        values = table.reshape(-1)
        lo0, lo1, hi0, hi1 = (values.take(ix) for ix in self.idx)
        lo1 -= lo0
        lo1 *= self.f
        lo1 += lo0
        hi1 -= hi0
        hi1 *= self.f
        hi1 += hi0
        lo1 *= self.one_minus_w
        hi1 *= self.w
        lo1 += hi1
        return lo1
