"""Properties of the BEMT over rotor geometry and operating conditions (hypothesis).

A linear section with its stall far away (C_L = 5.7 alpha up to 5.0, i.e. stall at 50 deg,
C_D = 0.01) keeps every case below stall, which each test checks at every station rather
than assumes. The climb rate is given in units of the rotor's hover induced velocity v_h at
8 deg collective, from -3 v_h to +3 v_h (descent, the vortex-ring range, hover, climb);
the collective is swept through zero thrust, around the no-inflow angle at 0.75 R. Cases
are kept small (a few hundred points) so that the module runs in seconds.
"""

from __future__ import annotations

import importlib
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from helicalc.airfoil.polar import LinearPolar
from helicalc.atmosphere import isa
from helicalc.results import OperatingConditions
from helicalc.rotor import Rotor, stations_of
from helicalc.theory.bemt import BemtOptions, solve
from helicalc.theory.losses import PrandtlLoss

LIFT_SLOPE, CL_MAX = 5.7, 5.0  # [1/rad], [-]: "stall" at 50 deg, above every incidence met here (the
# root sections of a rotor climbing or descending at 3 v_h meet the air at up to about 45 deg)
AIR = isa(0.0)
STATIONS = 100  # [-] the default: the outermost station at x = 0.995 R or beyond, where the tip loss's
# features are narrowest (with fewer stations the tip fold below is smoothed away)


@st.composite
def rotors(draw):
    """A rotor inside and somewhat beyond the notes' design table: 2-5 blades, solidity
    0.04-0.12, twist -12 to 0 deg, tip speed 150-220 m/s, root cutout 0.2-0.3 R (further in,
    the root sections at 3 v_h meet the air beyond any attached-flow incidence)."""
    blades = draw(st.integers(2, 5))
    radius = draw(st.floats(1.0, 8.0))
    cutout = draw(st.floats(0.2, 0.3)) * radius
    solidity = draw(st.floats(0.04, 0.12))
    twist = math.radians(draw(st.floats(-12.0, 0.0)))
    tip_speed = draw(st.floats(150.0, 220.0))
    chord = solidity * math.pi * radius / blades
    polar = LinearPolar(lift_slope=LIFT_SLOPE, cl_max=CL_MAX, cd0=0.01)
    return Rotor.linear(blades, radius, cutout, chord, twist, polar), tip_speed / radius


def _conditions(collective, climb_rate, omega):
    return OperatingConditions.broadcast(collective, climb_rate, omega, AIR.density, AIR.speed_of_sound)


def _hover_induced_velocity(rotor, omega, options):
    hover = solve(rotor, _conditions(math.radians(8.0), 0.0, omega), options, spanwise=False)
    return float(hover.performance.hover_induced_velocity[0])


def _below_stall(solution):
    return bool(np.nanmax(np.abs(solution.spanwise.alpha)) < CL_MAX / LIFT_SLOPE)


def _tip_fold_share(rotor, sol, per_length):
    """Per point, the part [N or W] of a total carried by the stations inside the tip loss's
    narrow feature, |sin phi| < 8 g with g = (b/2)(1 - x)/x the station's tip constant
    (PrandtlLoss): per_length (dT/dr [N/m] or dQ/dr Omega [W/m]) times the annulus width."""
    blade = stations_of(rotor, STATIONS)
    g = PrandtlLoss().tip_constant(rotor.blades, blade.r_over_r)
    inside = np.abs(np.sin(sol.spanwise.inflow_angle)) < 8.0 * g[None, :]
    return np.sum(np.where(inside, np.abs(per_length) * blade.width[None, :], 0.0), axis=1)


@settings(max_examples=20, deadline=None)
@given(rotors(), st.floats(-3.0, 3.0), st.sampled_from(["prandtl", "none"]))
def test_thrust_rises_with_collective_through_zero_thrust(case, climb_ratio, tip_loss):
    """Below stall, thrust rises strictly with collective at every climb rate from -3 v_h to
    +3 v_h, through zero thrust (the collective spans +-5 deg about the no-inflow angle at
    0.75 R, so the thrust changes sign).

    Without tip loss every station has one root (none is flagged multiple_roots): below
    stall C_n rises with the incidence and the momentum side with the induced flow, so R
    falls monotonically in phi and the thrust rises. With Prandtl's factor that is not true
    everywhere, and the property is narrowed: as the outermost stations' inflow angle passes
    zero (their local ideal autorotation, V_z / v_h near -1.85 and, mirrored, +1.85) F rises
    to 1 within |sin phi| of a few times the station constant g, the residual there has
    three roots and the first one from the no-inflow angle ends at a fold, so the station's
    thrust drops (measured: Caradonna-Tung geometry, 100 stations, linear section, by up to
    1 % of the rotor's thrust; docs/descent.md). A fall of the total is allowed only up to
    the thrust of the stations inside that feature at the two points (_tip_fold_share)."""
    rotor, omega = case
    options = BemtOptions(stations=STATIONS, tip_loss=tip_loss)
    climb_rate = climb_ratio * _hover_induced_velocity(rotor, omega, options)
    no_inflow = math.atan2(climb_rate, 0.75 * omega * rotor.radius)
    collective = no_inflow + np.radians(np.linspace(-5.0, 5.0, 41))
    sol = solve(rotor, _conditions(collective, climb_rate, omega), options)
    assert sol.converged.all()
    assert _below_stall(sol)
    thrust = sol.performance.thrust
    assert thrust[0] < 0 < thrust[-1]
    rise = np.diff(thrust)
    if tip_loss == "none":
        assert not sol.multiple_roots.any()
        assert np.all(rise > 0)
    else:
        share = _tip_fold_share(rotor, sol, sol.spanwise.thrust_per_length)
        assert np.all((rise > 0) | (-rise <= share[:-1] + share[1:]))


@settings(max_examples=10, deadline=None)
@given(rotors(), st.floats(0.0, 8.0), st.sampled_from(["prandtl", "none"]))
def test_thrust_and_power_are_continuous_in_climb_rate(case, collective_deg, tip_loss):
    """Below stall (collective 0 to 8 deg), power and thrust are continuous in climb rate from
    -3 v_h to +3 v_h: on a grid of
    step h = 0.02 v_h no neighbour step exceeds the bound its neighbours allow.

    The bound, derived: for a function with a bounded second derivative f'' the step
    d_k = f(V_k+1) - f(V_k) differs from its neighbours' by at most |f''| h^2, and at a
    kink (hover: the curve's slope changes there, docs/descent.md) by the jump of the slope
    times h, which is at most the larger of the two one-sided slopes times h. So
    |d_k| <= 2 max(|d_k-1|, |d_k+1|) + |f''| h^2 holds for a continuous f; with
    |f''| h^2 taken as 1e-4 of the thrust (power) scale (a curvature that would bend the
    curve by its whole scale over a hundredth of the range) a jump of 1e-3 of the scale
    fails it (test_the_continuity_bound_sees_a_fold). With Prandtl's factor the tip fold of
    test_thrust_rises_with_collective_through_zero_thrust is a genuine step, allowed up to
    the share of the stations inside the tip feature."""
    rotor, omega = case
    options = BemtOptions(stations=STATIONS, tip_loss=tip_loss)
    v_h = _hover_induced_velocity(rotor, omega, options)
    climb = v_h * np.linspace(-3.0, 3.0, 301)
    sol = solve(rotor, _conditions(math.radians(collective_deg), climb, omega), options)
    assert sol.converged.all()
    assert _below_stall(sol)
    span = sol.spanwise
    for values, per_length in ((sol.performance.thrust, span.thrust_per_length),
                               (sol.performance.power, span.torque_per_length * omega)):
        allowed = 0.0
        if tip_loss != "none":
            share = _tip_fold_share(rotor, sol, per_length)
            allowed = share[:-1] + share[1:]
        assert not _jumps(values, allowed).any()


def _jumps(values, allowed=0.0):
    """Where a neighbour step of values exceeds the continuity bound of
    test_thrust_and_power_are_continuous_in_climb_rate, |d_k| > 2 max(|d_k-1|, |d_k+1|) +
    1e-4 scale + allowed (a genuine step's allowance per step, or 0)."""
    steps = np.abs(np.diff(values))
    scale = np.ptp(values) + np.max(np.abs(values))
    neighbours = np.maximum(np.concatenate(([0.0], steps[:-1])), np.concatenate((steps[1:], [0.0])))
    return steps > 2.0 * neighbours + 1e-4 * scale + allowed


def test_the_continuity_bound_sees_a_fold():
    """The bound is not blind: the bundled rotor at 8 deg in deep descent, past stall, has
    genuine folds (a station's stalled root meets its middle root and the first root from
    the no-inflow angle moves to the attached one: docs/descent.md); on the same grid step
    of 0.02 v_h the bound finds them, and the points beside each are flagged multiple_roots."""
    import helicalc

    study = helicalc.load("default", stations=STATIONS)
    v_h = 8.787  # [m/s] the rotor's hover v_h at 8 deg (README example output)
    result = helicalc.solve(study, climb_rate_m_s=v_h * np.arange(-4.5, -2.5, 0.02), spanwise=False)
    jumps = _jumps(result.power_w)
    assert jumps.any()
    at = np.flatnonzero(jumps)
    assert np.all(result.multiple_roots[at] | result.multiple_roots[at + 1])


@settings(max_examples=20, deadline=None)
@given(rotors(), st.floats(-3.0, 3.0), st.floats(-10.0, 25.0),
       st.sampled_from(["prandtl", "none"]), st.booleans())
def test_every_point_is_converged_with_finite_values_or_flagged(case, climb_ratio, collective_deg, tip_loss,
                                                                 swirl):
    """Every point is either converged with finite totals and stations, or flagged: not
    converged, its totals NaN and its failed stations listed (here over collectives that
    reach past stall, and the solver's options)."""
    rotor, omega = case
    options = BemtOptions(stations=STATIONS, tip_loss=tip_loss, swirl=swirl)
    climb_rate = climb_ratio * _hover_induced_velocity(rotor, omega, options)
    collective = math.radians(collective_deg) + np.radians(np.linspace(-2.0, 2.0, 5))
    sol = solve(rotor, _conditions(collective, climb_rate, omega), options)
    perf = sol.performance
    for i in range(collective.size):
        if sol.converged[i]:
            assert np.isfinite([perf.thrust[i], perf.power[i], perf.torque[i], perf.ct[i]]).all()
            assert np.isfinite(sol.spanwise.inflow_angle[i]).all()
            assert sol.failed_stations[i] == ()
        else:
            assert np.isnan(perf.thrust[i]) and np.isnan(perf.power[i])
            assert len(sol.failed_stations[i]) > 0


def test_the_answers_do_not_depend_on_the_block_size(monkeypatch):
    # every element is solved on its own: the default blocks (about BLOCK_ELEMENTS elements,
    # evened out over the points), blocks of 7 points and one block of all the points give the
    # same numbers bit for bit, through climb with negative-thrust root stations (the search,
    # whose elements the solve gathers over the blocks when they are a few of each) and descent
    # (the nested swirl solve of the empirical curve)
    polar = LinearPolar(lift_slope=6.07, cl_max=1.2, cd0=0.0081)
    rotor = Rotor.linear(2, 1.143, 0.19, 0.1905, 0.0, polar)
    atm = isa(0.0)
    cond = OperatingConditions.broadcast(math.radians(8.0), np.linspace(-15.0, 15.0, 301), 130.9,
                                         atm.density, atm.speed_of_sound)
    default = BemtOptions(stations=100)
    assert default.chunk_points is None and default.block_points(301) < 301
    solver = importlib.import_module("helicalc.theory.bemt.solve")
    gathered = []
    solve_deferred = solver._solve_deferred

    def counted(rotor, opts, deferred, out):
        gathered.append(sum(at.size for at, _ in deferred))
        return solve_deferred(rotor, opts, deferred, out)

    monkeypatch.setattr(solver, "_solve_deferred", counted)
    whole = solve(rotor, cond, default)
    assert sum(gathered) > 0  # the climb blocks' search elements were solved together
    small = solve(rotor, cond, BemtOptions(stations=100, chunk_points=7))
    gathered.clear()
    single = solve(rotor, cond, BemtOptions(stations=100, chunk_points=301))
    assert gathered == []  # one block: nothing to gather
    for other in (small, single):
        for name in ("thrust_per_length", "torque_per_length", "inflow_angle", "swirl_velocity", "multiple_roots",
                     "empirical", "converged", "cl", "mach", "tip_loss_factor"):
            assert np.array_equal(getattr(whole.spanwise, name), getattr(other.spanwise, name), equal_nan=True), name
        assert np.array_equal(whole.iterations, other.iterations)
        assert np.array_equal(whole.performance.thrust, other.performance.thrust, equal_nan=True)
