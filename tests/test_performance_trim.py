"""Collective trim (helicalc.performance.trim): thrust equals the demand at the returned collective.

Every check re-solves the BEMT independently at the collective the trim
returned, so it tests the answer, not the trim's own bookkeeping.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from helicalc.airfoil.polar import LinearPolar
from helicalc.atmosphere import GRAVITY, isa
from helicalc.config import load_study
from helicalc.performance.trim import (
    BELOW_RANGE,
    BEYOND_STALL,
    NOT_SOLVED,
    THRUST_CHECK_RTOL,
    TRIMMED,
    mask_solution,
    required_thrust,
    trim_collective,
)
from helicalc.results import OperatingConditions
from helicalc.rotor import Rotor
from helicalc.theory.bemt import BemtOptions, solve

# The trim stops at |T/T_req - 1| <= 1e-10 and rejects anything above 1e-7;
# re-solving at the returned collective must reproduce the demand to well
# within the looser bound (the BEMT itself is converged to 1e-12 rad in phi).
TIGHT = 1e-8


@pytest.fixture(scope="module")
def case(configs_dir):
    return load_study(configs_dir / "default.toml")


def _resolve(case, collective, climb_rate, density, sound):
    cond = OperatingConditions.broadcast(collective, climb_rate, case.flight.omega, density, sound)
    return solve(case.rotor, cond, case.options)


def test_required_thrust_includes_download():
    assert required_thrust(1000.0) == pytest.approx(1000.0 * GRAVITY, rel=1e-15)
    assert required_thrust(1000.0, 0.04) == pytest.approx(1040.0 * GRAVITY, rel=1e-15)


def test_thrust_equals_weight_at_the_returned_collective(case):
    weights = np.array([400.0, 800.0, 1200.0, 1450.0, 2000.0, 2800.0, 3400.0])
    atm = isa(0.0)
    t_req = required_thrust(weights)
    result = trim_collective(case.rotor, t_req, 0.0, case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options)
    assert list(result.status) == [TRIMMED] * weights.size
    check = _resolve(case, result.collective, 0.0, atm.density, atm.speed_of_sound)
    assert check.all_converged
    np.testing.assert_allclose(check.performance.thrust, t_req, rtol=TIGHT)
    # the solution carried by the result is the same one
    np.testing.assert_allclose(result.solution.performance.thrust, t_req, rtol=TIGHT)
    # collective rises with weight; the bundled rotor lifts ~1450 kg at 8 deg (its file says so)
    assert np.all(np.diff(result.collective) > 0)
    assert math.degrees(result.collective[3]) == pytest.approx(8.0, abs=0.05)


def test_trim_over_weight_altitude_and_climb_rate_in_one_call(case):
    weights = np.repeat([1000.0, 1800.0], 6)
    altitudes = np.tile([0.0, 0.0, 2000.0, 2000.0, 4000.0, 4000.0], 2)
    climb = np.tile([0.0, 5.0], 6)
    atm = isa(altitudes)
    t_req = required_thrust(weights, 0.03)
    result = trim_collective(case.rotor, t_req, climb, case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options)
    assert np.all(result.trimmed)
    check = _resolve(case, result.collective, climb, atm.density, atm.speed_of_sound)
    np.testing.assert_allclose(check.performance.thrust, t_req, rtol=TIGHT)
    c = result.collective.reshape(2, 3, 2)
    assert np.all(c[:, :, 1] > c[:, :, 0])  # climbing needs more collective
    assert np.all(np.diff(c, axis=1) > 0)  # so does altitude
    # one point at a time gives the same answer as the vectorised call
    alone = trim_collective(case.rotor, t_req[7], climb[7], case.flight.omega, atm.density[7],
                            atm.speed_of_sound[7], case.options)
    assert alone.collective[0] == pytest.approx(result.collective[7], abs=1e-9)


def test_trim_in_a_slow_descent(case):
    atm = isa(0.0)
    t_req = required_thrust(1450.0)
    result = trim_collective(case.rotor, t_req, -2.0, case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options)
    if result.status[0] == TRIMMED:  # the descent model decides whether the thrust curve is smooth here
        check = _resolve(case, result.collective, -2.0, atm.density, atm.speed_of_sound)
        assert check.performance.thrust[0] == pytest.approx(t_req, rel=THRUST_CHECK_RTOL)
    else:
        assert result.status[0] == "not converged"


def test_impossible_weight_is_beyond_stall(case):
    atm = isa(0.0)
    heavy = required_thrust(np.array([6000.0, 20000.0]))
    result = trim_collective(case.rotor, heavy, 0.0, case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options)
    assert list(result.status) == [BEYOND_STALL, BEYOND_STALL]
    assert np.all(np.isnan(result.collective))
    assert not np.any(result.solution.converged)
    assert np.all(np.isnan(result.solution.performance.thrust))
    # what the rotor can do: below the demand, at a collective inside the grid, and a
    # demand just below it does trim
    assert np.all(result.max_thrust < heavy)
    assert 10.0 < math.degrees(result.max_thrust_collective[0]) < 40.0
    just_below = trim_collective(case.rotor, 0.999 * result.max_thrust[0], 0.0, case.flight.omega,
                                 atm.density, atm.speed_of_sound, case.options)
    assert just_below.status[0] == TRIMMED
    assert just_below.collective[0] <= result.max_thrust_collective[0]


def test_a_rotor_that_never_stalls_stops_at_the_top_of_the_grid():
    polar = LinearPolar(lift_slope=2 * math.pi, cl_max=50.0, cd0=0.01)
    rotor = Rotor.linear(2, 1.0, 0.1, 0.06, math.radians(-8.0), polar)
    atm = isa(0.0)
    result = trim_collective(rotor, 1e6, 0.0, 150.0, atm.density, atm.speed_of_sound, BemtOptions(stations=40))
    assert result.status[0] == BEYOND_STALL
    assert math.degrees(result.max_thrust_collective[0]) == pytest.approx(40.0)


def test_demand_below_the_grid_is_reported(case):
    atm = isa(0.0)
    grid = np.radians(np.arange(6.0, 20.0, 1.0))
    result = trim_collective(case.rotor, 100.0, 0.0, case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options, grid=grid)
    assert result.status[0] == BELOW_RANGE


def test_no_demand_is_not_solved(case):
    atm = isa(0.0)
    result = trim_collective(case.rotor, [np.nan, 0.0, required_thrust(1000.0)], 0.0, case.flight.omega,
                             atm.density, atm.speed_of_sound, case.options)
    assert list(result.status) == [NOT_SOLVED, NOT_SOLVED, TRIMMED]


def test_mask_solution_blanks_points(case):
    sol = solve(case.rotor, case.conditions(collective=np.radians([6.0, 8.0])), case.options)
    masked = mask_solution(sol, [True, False])
    assert list(masked.converged) == [True, False]
    assert np.isfinite(masked.performance.thrust[0]) and np.isnan(masked.performance.thrust[1])
    assert not masked.spanwise.converged[1].any() and masked.spanwise.converged[0].all()
    assert np.isnan(masked.spanwise.cl[1]).all()
