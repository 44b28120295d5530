"""Compressibility rules on C_L for a section polar measured at one Mach number.

One frozen dataclass per rule, each with a ``name``, ``active`` (whether the
Mach number changes anything) and a method
``lift(cl, mach, reference_mach) -> C_L`` [-], and one registry,
COMPRESSIBILITY, from the name a polar file or rotor file gives to the rule:

- "none" (NoCompressibility): C_L as measured, at every Mach number;
- "prandtl-glauert" (PrandtlGlauert): Glauert (1928), C_L = C_L0 / sqrt(1 - M^2);
- "karman-tsien" (KarmanTsien): von Karman (1941), Tsien (1939), applied to C_L
  as to C_p;
- "compressible-stall" (CompressibleStall): Prandtl-Glauert on the attached-flow
  lift only, C_Lmax and the stall incidence falling with Mach number (a NACA 0012
  trend), the table's post-stall rows moved down with the stall, and Korn/Lock
  wave drag from the section's thickness. It acts on the incidence at which the
  table is read as well as on C_L and C_D: it has ``needs_incidence = True`` and
  coefficients(read, ...) instead of lift(), which the polars call.

The first three rules act on C_L alone, at every incidence, as they always have
(a file naming one of them means what it meant). Each rule refers C_L to the
Mach number of the measurement (reference_mach) and evaluates its factor at
min(|M|, MACH_CAP). A new rule is one dataclass here and one entry of
COMPRESSIBILITY. helicalc.airfoil.corrections keeps the
functional forms (compressible_lift, compressibility_factor,
COMPRESSIBILITY_MODELS), delegating to these objects.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

MACH_CAP = 0.95  # [-] compressibility factors are evaluated at min(M, MACH_CAP)


def _beta(mach):
    """Prandtl-Glauert's beta = sqrt(1 - M^2) [-] at min(|mach|, MACH_CAP) [-] (a float for a
    scalar mach, else an array)."""
    if np.ndim(mach) == 0:
        m = min(abs(float(mach)), MACH_CAP)
        return float(np.sqrt(1.0 - m * m))
    m = np.minimum(np.abs(mach), MACH_CAP)
    return np.sqrt(1.0 - m * m)


@dataclass(frozen=True)
class NoCompressibility:
    """No compressibility rule: C_L at any Mach number is C_L as measured.

    For tables that already hold the Mach dependence (measured at several Mach
    numbers) and analytic sections that ignore it.
    """

    name: str = field(default="none", init=False)
    summary: ClassVar[str] = "C_L as measured at every Mach number"
    active: ClassVar[bool] = False  # the Mach number changes nothing

    def factor(self, mach, reference_mach: float = 0.0):
        """C_L(M) / C_L(M_ref) [-] at Mach number mach [-]: 1 (an array of mach's shape)."""
        return np.ones_like(np.asarray(mach, dtype=float))

    def lift(self, cl, mach, reference_mach: float = 0.0):
        """C_L [-] at Mach number mach [-] from C_L cl [-] measured at reference_mach [-]:
        cl, broadcast against mach."""
        return np.asarray(cl, dtype=float) * self.factor(mach, reference_mach)


@dataclass(frozen=True)
class PrandtlGlauert:
    """Prandtl-Glauert rule (H. Glauert, "The effect of compressibility on the lift of an
    aerofoil", Proc. R. Soc. Lond. A 118, 1928): C_L = C_L0 / beta, beta = sqrt(1 - M^2).

    Referred to the measurement's Mach number: C_L(M) = C_L(M_ref) beta_ref / beta,
    with both Mach numbers held at MACH_CAP above it.
    """

    name: str = field(default="prandtl-glauert", init=False)
    summary: ClassVar[str] = "C_L / sqrt(1 - M^2), referred to the table's Mach number (Glauert 1928)"
    active: ClassVar[bool] = True

    def factor(self, mach, reference_mach: float = 0.0):
        """C_L(M) / C_L(M_ref) [-] = beta_ref / beta at Mach number mach [-] for a polar measured
        at reference_mach [-]."""
        return _beta(reference_mach) / _beta(mach)

    def lift(self, cl, mach, reference_mach: float = 0.0):
        """C_L [-] at Mach number mach [-] from C_L cl [-] measured at reference_mach [-]:
        cl beta_ref / beta."""
        return np.asarray(cl, dtype=float) * self.factor(mach, reference_mach)


@dataclass(frozen=True)
class KarmanTsien:
    """Karman-Tsien rule (H. S. Tsien, "Two-dimensional subsonic flow of compressible
    fluids", J. Aeronaut. Sci. 6, 1939, the eq. for C_p; T. von Karman, "Compressibility
    effects in aerodynamics", J. Aeronaut. Sci. 8, 1941), applied to C_L as to the
    suction-side pressure coefficient -C_L:

        C_L = C0 / (beta - k |C0|),  k = M^2 / (2 (1 + beta)),

    with C0 the incompressible value recovered from the reference Mach number,
    C0 = C_ref beta_ref / (1 + k_ref |C_ref|). The denominator is kept at or above
    beta / 2 so the rule cannot diverge at high C_L. Mach numbers are held at
    MACH_CAP above it. The factor depends on C_L itself: there is no factor().
    """

    name: str = field(default="karman-tsien", init=False)
    summary: ClassVar[str] = "Karman-Tsien rule on C_L, referred to the table's Mach number (Tsien 1939)"
    active: ClassVar[bool] = True

    def lift(self, cl, mach, reference_mach: float = 0.0):
        """C_L [-] at Mach number mach [-] from C_L cl [-] measured at reference_mach [-]."""
        cl = np.asarray(cl, dtype=float)
        b_ref = _beta(reference_mach)
        m_ref = min(abs(float(reference_mach)), MACH_CAP)
        k_ref = m_ref * m_ref / (2.0 * (1.0 + b_ref))
        c0 = cl * b_ref / (1.0 + k_ref * np.abs(cl))
        b = _beta(mach)
        m = np.minimum(np.abs(np.asarray(mach, dtype=float)), MACH_CAP)
        k = m * m / (2.0 * (1.0 + b))
        return c0 / np.maximum(b - k * np.abs(c0), 0.5 * b)


# ----------------------------------------------------------------------------- past stall

# C_Lmax(M) / C_Lmax(0) [-] of a NACA 0012 section: the pre-stall maxima of each Mach
# column of the C81 NACA 0012 deck "PROFILO NACA 0012" "as circulated with open rotorcraft
# codes" (the project's tests/data/c81_format_sample.c81; also in the public repository
# federico-savorgnan/paraglidyn as naca0012.c81), divided by its M = 0 value 1.334:
# 1.334 (M 0 and 0.2), 1.28 (0.3), 1.13 (0.4), 1.00 (0.5), 0.98 (0.6 and 0.7), 0.85
# (0.75), 0.82 (0.8), 0.74 (0.9). The deck states no provenance: this is an empirical
# trend of the kind rotorcraft tables carry (C_Lmax falling by about 40 % from low speed
# to M 0.8), not a measurement, and no multi-Mach NACA 0012 table with a citable source
# could be transcribed for this project (docs/polars.md). Held at the ends outside 0..0.9.
CLMAX_TREND_MACH = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9)
CLMAX_TREND_RATIO = tuple(round(c / 1.334, 4) for c in
                          (1.334, 1.334, 1.28, 1.13, 1.00, 0.98, 0.98, 0.85, 0.82, 0.74))
KORN_FACTOR = 0.87  # [-] Korn's technology factor kappa_A of conventional (NACA) sections
LOCK_RISE = 20.0  # [-] Lock's C_D,w = 20 (M - M_crit)^4
# M_dd - M_crit [-]: Lock's rise has dC_D/dM = 0.1 at M_dd, so 80 (M_dd - M_crit)^3 = 0.1
KORN_CRIT_OFFSET = (0.1 / 80.0) ** (1.0 / 3.0)
ALPHA_FULLY_SEPARATED = np.pi / 4  # [rad] from here to 90 deg the table is used as it is


@dataclass(frozen=True)
class StallPoints:
    """Where a section's attached flow ends, from its table at the measurement's Mach
    number: zero-lift incidence alpha0 [rad], the incidences of the pre-stall maximum
    and minimum of C_L, alpha_pos and alpha_neg [rad], and those C_L, cl_pos > 0 and
    cl_neg < 0 [-], and the C_D there, cd_pos and cd_neg [-]. Floats, or arrays of one
    shape (one set per element)."""

    alpha0: float
    alpha_pos: float
    alpha_neg: float
    cl_pos: float
    cl_neg: float
    cd_pos: float = 0.0
    cd_neg: float = 0.0

    FIELDS: ClassVar[tuple[str, ...]] = ("alpha0", "alpha_pos", "alpha_neg", "cl_pos", "cl_neg",
                                         "cd_pos", "cd_neg")

    @classmethod
    def of_table(cls, alpha, cl, cd) -> StallPoints:
        """The stall points of one table row: alpha [rad] ascending over -pi..pi, cl, cd [-].

        alpha0 is the zero crossing of C_L nearest 0 deg; alpha_pos the first incidence
        above alpha0 where C_L stops rising (the first local maximum: post-stall rows that
        rise again, as flat-plate lift near 45 deg does, are not the stall), alpha_neg the
        same below alpha0. A row with no such point within +-45 deg uses its value at
        +-45 deg.
        """
        alpha = np.asarray(alpha, dtype=float)
        cl = np.asarray(cl, dtype=float)
        front = np.flatnonzero(np.abs(alpha) <= ALPHA_FULLY_SEPARATED + 1e-12)
        a, c = alpha[front], cl[front]
        crossing = np.flatnonzero((c[:-1] <= 0) & (c[1:] > 0))
        if crossing.size:
            i = crossing[np.argmin(np.abs(a[crossing]))]
            alpha0 = float(a[i] - c[i] * (a[i + 1] - a[i]) / (c[i + 1] - c[i]))
        else:
            alpha0 = 0.0
        def first_turn(side, turns):
            if side.size == 0:
                return None
            found = side[:-1][turns(np.diff(c[side]))]
            return float(a[found[0]]) if found.size else float(a[side[-1]])

        far = ALPHA_FULLY_SEPARATED
        a_pos = first_turn(np.flatnonzero(a > alpha0), lambda d: d < 0)
        a_neg = first_turn(np.flatnonzero(a < alpha0)[::-1], lambda d: d > 0)
        a_pos = far if a_pos is None else a_pos
        a_neg = -far if a_neg is None else a_neg
        cl_at = np.interp([a_pos, a_neg], alpha, cl)
        cd_at = np.interp([a_pos, a_neg], alpha, np.asarray(cd, dtype=float))
        return cls(alpha0, a_pos, a_neg, float(max(cl_at[0], 1e-6)), float(min(cl_at[1], -1e-6)),
                   float(cd_at[0]), float(cd_at[1]))

    @classmethod
    def linear(cls, lift_slope: float, cl_max: float) -> StallPoints:
        """The stall points of the analytic section C_L = a alpha clipped at +-cl_max:
        lift_slope a [1/rad], cl_max [-]."""
        alpha_s = cl_max / lift_slope
        return cls(0.0, alpha_s, -alpha_s, cl_max, -cl_max)

    @staticmethod
    def stack(points) -> StallPoints:
        """One StallPoints of arrays from several (one per table), for per-element indexing."""
        return StallPoints(*(np.array([getattr(p, k) for p in points]) for k in StallPoints.FIELDS))

    def take(self, index) -> StallPoints:
        """The stall points of the tables index (an integer array) of a stacked set."""
        return StallPoints(*(np.take(getattr(self, k), index) for k in self.FIELDS))


@dataclass(frozen=True)
class CompressibleStall:
    """Compressibility of a single-Mach section past stall: Prandtl-Glauert on the
    attached-flow lift only, a maximum lift and a stall incidence that fall with Mach
    number, and a drag rise past the drag-divergence Mach number.

    With k = beta_ref / beta (PrandtlGlauert, Glauert 1928; Mach numbers held at
    MACH_CAP) and r(M) the C_Lmax(M) / C_Lmax(0) trend of a NACA 0012 section
    (CLMAX_TREND_*, an empirical trend: see there), at Mach number M:

    - attached flow (between the stall incidences): C_L = k C_L,table(alpha), limited to
      C_Lmax(M) = G cl_pos (and G cl_neg below), G = k q, q = min(1, r(M) / (r(M_ref) k)):
      C_Lmax falls with r(M) and is never raised above the table's own scaled by k;
    - the stall incidence falls to alpha0 + q (alpha_s - alpha0) on each side (where the
      scaled attached lift reaches the lowered C_Lmax, the lift curve taken as straight
      from alpha0 to the stall);
    - past stall, up to 45 deg (ALPHA_FULLY_SEPARATED), the table's own post-stall rows,
      their incidence axis stretched linearly from [alpha_s(M), 45 deg] onto
      [alpha_s, 45 deg], their C_L scaled by a factor going linearly from G at the
      stall to 1 at 45 deg (C_L and C_D stay continuous); from 45 to 180 deg
      (fully separated, bluff-body flow) the table as it is;
    - C_D: the table's (past stall at the stretched incidence, less the step between the
      table's C_D at its own stall and at the lowered one, faded out by 45 deg) plus the
      wave drag of
      Lock's fourth-power rise, C_D,w = 20 (M - M_crit)^4 above M_crit, with Korn's
      drag-divergence Mach number M_dd = kappa_A - t/c - |C_L| / 10, kappa_A = 0.87
      (conventional sections) and M_crit = M_dd - (0.1 / 80)^(1/3) (so that dC_D/dM =
      0.1 at M_dd). Korn's relation: D. Korn, 1970, in its form by W. H. Mason,
      "Configuration Aerodynamics", Virginia Tech, ch. 7 (transonic aerodynamics of
      airfoils), and B. Malone and W. H. Mason, J. Aircraft 32(2), 1995; Lock's rise:
      R. C. Lock, as used there. No wave drag when the thickness t/c is None.

    Below the table's Mach number (q = 1) the attached part is the Prandtl-Glauert rule
    up to the table's own stall and the rest is the table: the rule changes nothing at
    the measurement's Mach number itself (k = 1, q = 1, G = 1, no wave drag below
    M_crit). It acts on incidences (not on C_L alone): the polars call coefficients()
    with a function that reads their table.
    """

    name: str = field(default="compressible-stall", init=False)
    summary: ClassVar[str] = ("Prandtl-Glauert on attached lift; C_Lmax and stall incidence fall "
                              "with M; Korn/Lock drag rise (needs thickness)")
    needs_incidence: ClassVar[bool] = True
    active: ClassVar[bool] = True

    @staticmethod
    def clmax_ratio(mach):
        """r(M) = C_Lmax(M) / C_Lmax(0) [-] at Mach number mach [-] (CLMAX_TREND_*)."""
        return np.interp(np.abs(mach), CLMAX_TREND_MACH, CLMAX_TREND_RATIO)

    def factors(self, mach, reference_mach: float = 0.0):
        """(k, q) [-] at Mach number mach [-] for a table measured at reference_mach [-]:
        k = beta_ref / beta, q = min(1, r(M) / (r(M_ref) k)) (the class docstring)."""
        k = _beta(reference_mach) / _beta(mach)
        q = np.minimum(1.0, self.clmax_ratio(mach) / (float(self.clmax_ratio(reference_mach)) * k))
        return k, q

    def coefficients(self, read, alpha, mach, reference_mach, stall: StallPoints, thickness):
        """(C_L [-], C_D [-]) at incidences alpha [rad] (in [-pi, pi)) and Mach numbers mach
        [-] of a table measured at reference_mach [-] with stall points stall and thickness
        t/c [-] (or None): read(alpha') -> (cl, cd) reads the table (element by element, at
        incidences of alpha's shape).

        Past stall C_D is the table's at the stretched incidence less the difference between
        the table's C_D at its own stall and at the lowered one, faded out linearly to 45 deg:
        C_D is continuous through the lowered stall."""
        k, q = self.factors(mach, reference_mach)
        g = k * q
        far = ALPHA_FULLY_SEPARATED
        s_pos = stall.alpha0 + q * (stall.alpha_pos - stall.alpha0)
        s_neg = stall.alpha0 + q * (stall.alpha_neg - stall.alpha0)
        above = alpha > s_pos
        below = alpha < s_neg
        if not (above.any() or below.any()):  # every element attached: the same numbers, one table read
            cl, cd = read(alpha)
            cl = np.clip(cl * k, g * stall.cl_neg, g * stall.cl_pos)
            return cl, np.maximum(cd, 0.0) + self.wave_drag(cl, mach, thickness)
        t_pos = np.clip((alpha - s_pos) / np.maximum(far - s_pos, 1e-9), 0.0, 1.0)
        t_neg = np.clip((s_neg - alpha) / np.maximum(far + s_neg, 1e-9), 0.0, 1.0)
        stretch_pos = above & (alpha < far)
        stretch_neg = below & (alpha > -far)
        stretched = np.where(stretch_pos, stall.alpha_pos + t_pos * (far - stall.alpha_pos),
                             np.where(stretch_neg, stall.alpha_neg - t_neg * (far + stall.alpha_neg), alpha))
        cl, cd = read(stretched)
        _, cd_s_pos = read(np.broadcast_to(s_pos, np.shape(alpha)))
        _, cd_s_neg = read(np.broadcast_to(s_neg, np.shape(alpha)))
        scale = np.where(above, g + (1.0 - g) * t_pos, np.where(below, g + (1.0 - g) * t_neg, k))
        cl = cl * scale
        cl = np.where(above | below, cl, np.clip(cl, g * stall.cl_neg, g * stall.cl_pos))
        cd = cd - np.where(stretch_pos, (stall.cd_pos - cd_s_pos) * (1.0 - t_pos),
                           np.where(stretch_neg, (stall.cd_neg - cd_s_neg) * (1.0 - t_neg), 0.0))
        return cl, np.maximum(cd, 0.0) + self.wave_drag(cl, mach, thickness)

    @staticmethod
    def wave_drag(cl, mach, thickness):
        """Lock's wave drag C_D,w [-] = 20 (M - M_crit)^4 above M_crit (else 0), M_crit =
        kappa_A - t/c - |C_L|/10 - (0.1/80)^(1/3) (Korn), at C_L cl [-], Mach number mach
        [-] (held at MACH_CAP) and thickness t/c [-] (None: 0)."""
        if thickness is None:
            return np.zeros(np.shape(cl))
        m = np.minimum(np.abs(mach), MACH_CAP)
        excess = np.maximum(m - (KORN_FACTOR - thickness - 0.1 * np.abs(cl) - KORN_CRIT_OFFSET), 0.0)
        squared = excess * excess
        return LOCK_RISE * (squared * squared)


CompressibilityModel = NoCompressibility | PrandtlGlauert | KarmanTsien | CompressibleStall

COMPRESSIBILITY: dict[str, CompressibilityModel] = {
    model.name: model for model in (NoCompressibility(), PrandtlGlauert(), KarmanTsien(), CompressibleStall())
}


def compressibility_model(name: str) -> CompressibilityModel:
    """The compressibility rule called name ("none", "prandtl-glauert", "karman-tsien",
    "compressible-stall");
    ValueError naming the allowed names for any other."""
    try:
        return COMPRESSIBILITY[name]
    except (KeyError, TypeError):
        allowed = ", ".join(COMPRESSIBILITY)
        raise ValueError(
            f"unknown compressibility model {name!r}; allowed: {allowed}"
        ) from None
