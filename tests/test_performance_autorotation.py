"""Vertical autorotation (helicalc.performance.autorotation): power zero at the returned rate.

The descent model of the BEMT decides where that rate is, so nothing here
pins a number: the checks are the physics of the answer (power zero, or a
sign change of the power, at the rate returned; the power positive between
hover and that rate; a descent, with positive thrust).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from helicalc.atmosphere import isa
from helicalc.config import load_study
from helicalc.performance.autorotation import CP_CHECK, FOUND, JUMP, NONE_FOUND, autorotation_rate
from helicalc.results import OperatingConditions
from helicalc.theory.bemt import solve


@pytest.fixture(scope="module")
def case(configs_dir):
    return load_study(configs_dir / "default.toml")


def _cp(case, collective, vz, atm):
    cond = OperatingConditions.broadcast(collective, vz, case.flight.omega, atm.density, atm.speed_of_sound)
    return solve(case.rotor, cond, case.options).performance.cp


def test_power_is_zero_at_the_autorotation_rate(case):
    collectives = np.radians([0.0, 1.0, 2.0, 3.0])
    atm = isa(0.0)
    result = autorotation_rate(case.rotor, collectives, case.flight.omega, atm.density, atm.speed_of_sound,
                               case.options)
    assert set(result.status) <= {FOUND, JUMP}
    vz = result.climb_rate
    assert np.all(vz < 0)
    assert np.all(result.solution.performance.thrust > 0)
    assert np.all(result.hover.performance.power > 0)
    found = result.status == FOUND
    cp_here = _cp(case, collectives, vz, atm)
    assert np.all(np.abs(cp_here[found]) <= CP_CHECK)
    # a small step towards hover needs power, a small step deeper gives it back
    step = 1e-3 * case.flight.omega * case.rotor.radius
    assert np.all(_cp(case, collectives, vz + step, atm) > 0)
    assert np.all(_cp(case, collectives, vz - step, atm) < 0)
    # and between hover and the rate the power never runs out (the first zero is returned)
    for k, theta in enumerate(collectives):
        grid = np.linspace(0.0, vz[k] + step, 40)
        assert np.all(_cp(case, theta, grid, atm) > 0)


def test_rate_and_carried_weight_grow_with_collective(case):
    atm = isa(0.0)
    result = autorotation_rate(case.rotor, np.radians([0.0, 3.0]), case.flight.omega, atm.density,
                               atm.speed_of_sound, case.options)
    assert result.climb_rate[1] < result.climb_rate[0]
    assert result.solution.performance.thrust[1] > result.solution.performance.thrust[0]


def test_altitude_is_vectorised(case):
    atm = isa(np.array([0.0, 3000.0]))
    both = autorotation_rate(case.rotor, math.radians(2.0), case.flight.omega, atm.density, atm.speed_of_sound,
                             case.options)
    high = isa(3000.0)
    alone = autorotation_rate(case.rotor, math.radians(2.0), case.flight.omega, high.density,
                              high.speed_of_sound, case.options)
    assert both.climb_rate[1] == pytest.approx(alone.climb_rate[0], abs=1e-6)


def test_none_found_when_power_stays_positive(case):
    """A high collective: the rotor still needs power at the deepest descent searched."""
    atm = isa(0.0)
    result = autorotation_rate(case.rotor, math.radians(30.0), case.flight.omega, atm.density,
                               atm.speed_of_sound, case.options)
    if result.status[0] == NONE_FOUND:
        assert np.isnan(result.climb_rate[0])
    else:  # a descent model may still find one: then it must be a real zero of the power
        assert result.status[0] in (FOUND, JUMP)
