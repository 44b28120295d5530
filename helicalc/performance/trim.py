"""Collective trim: the collective at which thrust equals a required thrust.

For every operating point (required thrust, climb rate, rotor speed, air) the
rotor is solved (helicalc.methods.solve: the options' method, the BEMT by
default) on a coarse collective grid (COLLECTIVE_GRID, one solve for all
points; points sharing a climb rate, rotor speed and air share their grid
solve). Along the grid the thrust rises with collective up to
stall, the first grid collective after which it stops rising; the bracket is
the grid interval, below stall, where thrust first reaches the demand. The
bracket is then closed by the vectorised Chandrupatla root finder
(helicalc.theory.rootfind.find_roots) whose residual, T / T_required - 1,
calls that solve on the points still running.

A point is
- TRIMMED: the root was found and the BEMT at the returned collective gives
  |T / T_required - 1| <= THRUST_CHECK_RTOL;
- BEYOND_STALL: no collective up to stall (or up to the top of the grid, if
  thrust is still rising there) lifts it; max_thrust and
  max_thrust_collective say what the rotor can do;
- BELOW_RANGE: already the lowest grid collective gives more thrust than
  required (a steep descent, or a tiny demand);
- NOT_CONVERGED: a BEMT point on the way did not converge, or the thrust
  jumps across the demand (a branch change of the station solutions, possible
  in descent) so that no collective gives it within the tolerance;
- NOT_SOLVED: the demand itself was not a positive finite number (for
  example, the tail rotor of a main rotor that could not be trimmed).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from helicalc.atmosphere import GRAVITY
from helicalc.results import OperatingConditions, RotorSolution
from helicalc.rotor import Rotor
from helicalc.methods import solve
from helicalc.theory.bemt import BemtOptions
from helicalc.theory.rootfind import find_roots

COLLECTIVE_GRID = np.radians(np.arange(-10.0, 40.0 + 0.5, 1.0))  # [rad] theta_75, -10 to 40 deg
THRUST_RTOL = 1e-10  # [-] root finder: stop when |T / T_required - 1| is below this
COLLECTIVE_XTOL = 1e-11  # [rad] root finder: or when the bracket is this narrow
THRUST_CHECK_RTOL = 1e-7  # [-] a trim whose final |T / T_required - 1| exceeds this is not converged

TRIMMED = "trimmed"
BEYOND_STALL = "beyond stall"
BELOW_RANGE = "below range"
NOT_CONVERGED = "not converged"
NOT_SOLVED = "not solved"
TRIM_STATES = (TRIMMED, BEYOND_STALL, BELOW_RANGE, NOT_CONVERGED, NOT_SOLVED)


def required_thrust(mass, download_fraction=0.0):
    """Thrust T = m g (1 + f) [N] for mass m [kg] and download fraction f [-]
    (the share of the weight added by the rotor wake pushing down on the fuselage)."""
    return np.asarray(mass, dtype=float) * GRAVITY * (1.0 + np.asarray(download_fraction, dtype=float))


@dataclass(frozen=True)
class TrimResult:
    """Trim of one rotor at n operating points.

    required_thrust [N]; collective theta_75 [rad] (NaN unless trimmed);
    status: one of TRIM_STATES per point; solution: the BEMT at the trim
    collective (its converged flag is False and its totals NaN where the point
    is not trimmed); max_thrust [N] and max_thrust_collective [rad]: the
    largest thrust on the collective grid below stall and where it is (NaN
    where the grid could not be used).
    """

    required_thrust: np.ndarray
    collective: np.ndarray
    status: np.ndarray
    solution: RotorSolution
    max_thrust: np.ndarray
    max_thrust_collective: np.ndarray

    @property
    def trimmed(self) -> np.ndarray:
        return self.status == TRIMMED


def mask_solution(solution: RotorSolution, keep) -> RotorSolution:
    """The solution with every point outside keep marked unconverged and its values NaN."""
    keep = np.asarray(keep, dtype=bool)
    perf = solution.performance
    blank = {f.name: np.where(keep, getattr(perf, f.name), np.nan) for f in dataclasses.fields(perf)}
    span = solution.spanwise
    span_blank = {}
    for f in dataclasses.fields(span):
        value = getattr(span, f.name)
        if np.ndim(value) != 2:
            continue
        value = np.asarray(value)
        # flags (converged, empirical) become False, numbers NaN
        span_blank[f.name] = value & keep[:, None] if value.dtype == bool else np.where(keep[:, None], value, np.nan)
    flags = {}
    for f in dataclasses.fields(solution):
        value = getattr(solution, f.name)
        if isinstance(value, np.ndarray) and value.dtype == bool and value.shape == keep.shape:
            flags[f.name] = value & keep
    return dataclasses.replace(
        solution,
        performance=dataclasses.replace(perf, **blank),
        spanwise=dataclasses.replace(span, **span_blank),
        **flags,
    )


def _flat(*arrays):
    parts = np.broadcast_arrays(*(np.atleast_1d(np.asarray(a, dtype=float)) for a in arrays))
    return [np.ascontiguousarray(p).ravel() for p in parts]


def trim_collective(
    rotor: Rotor,
    required_thrust,
    climb_rate,
    omega,
    density,
    speed_of_sound,
    options: BemtOptions | None = None,
    grid=COLLECTIVE_GRID,
) -> TrimResult:
    """Collective theta_75 [rad] at which the BEMT thrust equals required_thrust [N].

    climb_rate [m/s], omega [rad/s], density [kg/m^3], speed_of_sound [m/s]:
    scalars or arrays broadcast with required_thrust to n points. grid:
    ascending collectives [rad] to bracket the root on. Returns a TrimResult.
    """
    opts = options or BemtOptions()
    grid = np.asarray(grid, dtype=float)
    t_req, vz, om, rho, sound = _flat(required_thrust, climb_rate, omega, density, speed_of_sound)
    n, g = t_req.size, grid.size
    status = np.full(n, NOT_SOLVED, dtype=object)
    collective = np.full(n, np.nan)
    max_thrust = np.full(n, np.nan)
    max_coll = np.full(n, np.nan)
    active = np.flatnonzero(np.isfinite(t_req) & (t_req > 0))

    if active.size:
        # one grid solve per distinct condition (weights at one altitude share it)
        keys = np.stack([vz[active], om[active], rho[active], sound[active]], axis=1)
        unique, inverse = np.unique(keys, axis=0, return_inverse=True)
        inverse = np.ravel(inverse)
        m = unique.shape[0]
        grid_cond = OperatingConditions.broadcast(
            np.tile(grid, m), *(np.repeat(unique[:, k], g) for k in range(4))
        )
        thrust_grid = solve(rotor, grid_cond, opts).performance.thrust.reshape(m, g)[inverse]

        # the rising part of the thrust curve: up to the first grid step where thrust
        # stops rising (stall) or is not a number (a BEMT point that did not converge)
        rising = np.diff(thrust_grid, axis=1) > 0
        stops = ~rising
        end = np.where(stops.any(axis=1), np.argmax(stops, axis=1), g - 1)  # last index of the rising part
        index = np.arange(g)[None, :]
        in_part = index <= end[:, None]
        t_act = t_req[active]
        reaches = in_part & (thrust_grid >= t_act[:, None])
        has_cross = reaches.any(axis=1)
        first = np.argmax(reaches, axis=1)
        rows = np.arange(active.size)
        peak = thrust_grid[rows, end]
        stopped_on_nan = (end < g - 1) & ~np.isfinite(thrust_grid[rows, np.minimum(end + 1, g - 1)])
        first_ok = np.isfinite(thrust_grid[:, 0])
        max_thrust[active] = np.where(first_ok, peak, np.nan)
        max_coll[active] = np.where(first_ok, grid[end], np.nan)

        below = has_cross & (first == 0) & (thrust_grid[:, 0] > t_act)
        exact = has_cross & (first == 0) & ~below
        cross = has_cross & (first > 0)
        no_cross = ~has_cross
        status[active[below]] = BELOW_RANGE
        status[active[no_cross & first_ok & ~stopped_on_nan]] = BEYOND_STALL
        status[active[no_cross & (~first_ok | stopped_on_nan)]] = NOT_CONVERGED
        collective[active[exact]] = grid[0]
        status[active[exact]] = TRIMMED

        run = np.flatnonzero(cross)
        if run.size:
            pts = active[run]
            j = first[run]
            lower, upper = grid[j - 1], grid[j]
            f_lower = thrust_grid[run, j - 1] / t_req[pts] - 1.0
            f_upper = thrust_grid[run, j] / t_req[pts] - 1.0

            def residual(x, idx):
                p = pts[idx]
                cond = OperatingConditions.broadcast(x, vz[p], om[p], rho[p], sound[p])
                return solve(rotor, cond, opts).performance.thrust / t_req[p] - 1.0

            root = find_roots(residual, lower, upper, f_lower, f_upper,
                              xtol=COLLECTIVE_XTOL, ftol=THRUST_RTOL, max_iterations=60)
            collective[pts] = np.where(root.converged, root.x, np.nan)
            status[pts] = np.where(root.converged, TRIMMED, NOT_CONVERGED)

    trimmed = status == TRIMMED
    final = solve(rotor, OperatingConditions.broadcast(np.where(trimmed, collective, 0.0), vz, om, rho, sound), opts)
    with np.errstate(invalid="ignore", divide="ignore"):
        error = np.abs(final.performance.thrust / t_req - 1.0)
    bad = trimmed & ~(final.converged & (error <= THRUST_CHECK_RTOL))
    status[bad] = NOT_CONVERGED
    trimmed = status == TRIMMED
    collective = np.where(trimmed, collective, np.nan)
    return TrimResult(
        required_thrust=t_req, collective=collective, status=status.astype(str),
        solution=mask_solution(final, trimmed), max_thrust=max_thrust, max_thrust_collective=max_coll,
    )
