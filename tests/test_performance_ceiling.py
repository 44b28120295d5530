"""Power budget and hover ceiling (helicalc.performance.power, .ceiling).

The ceiling test re-trims the helicopter independently at the reported
altitude and checks that power required equals power available there.
"""

from __future__ import annotations

import numpy as np
import pytest

from helicalc.atmosphere import isa
from helicalc.config import air_state, load_study
from helicalc.performance.ceiling import (
    ABOVE_RANGE,
    NO_HOVER,
    POWER_LIMITED,
    STALL_LIMITED,
    STALL_LIMITED_TAIL,
    hover_ceiling,
)
from helicalc.performance.helicopter import trim_helicopter
from helicalc.performance.power import (
    SEA_LEVEL_DENSITY,
    TURBINE_SIMILARITY_EXPONENT,
    Engine,
    power_budget,
)
from helicalc.performance.trim import required_thrust


@pytest.fixture(scope="module")
def case(configs_dir):
    return load_study(configs_dir / "default.toml")


def _atmosphere(flight):
    def atm(h):
        a = air_state(flight, h)
        return a.density, a.speed_of_sound

    return atm


def test_bundled_engine_is_loaded_in_si(case):
    e = case.engine
    assert e.sea_level_power == 300e3
    assert (e.lapse_exponent, e.transmission_efficiency, e.accessory_share, e.tail_rotor_share) == (1.0, 0.95, 0.02, 0.0)


def test_power_available_lapse():
    engine = Engine(400e3, lapse_exponent=0.8)
    assert engine.available(isa(0.0).density) == pytest.approx(400e3, rel=1e-14)
    rho = isa(3000.0).density
    assert engine.available(rho) == pytest.approx(400e3 * (rho / SEA_LEVEL_DENSITY) ** 0.8, rel=1e-14)
    # the similarity exponent: delta sqrt(theta) = sigma^n in the ISA troposphere
    a = isa(5000.0)
    theta = a.temperature / 288.15
    delta = a.pressure / 101325.0
    sigma = a.density / SEA_LEVEL_DENSITY
    assert delta * np.sqrt(theta) == pytest.approx(sigma**TURBINE_SIMILARITY_EXPONENT, rel=1e-12)


def test_power_budget_formula():
    engine = Engine(500e3, transmission_efficiency=0.95, accessory_share=0.03)
    b = power_budget(np.array([100e3, 200e3]), np.array([8e3, 15e3]), engine, np.array([1.225, 1.0]))
    np.testing.assert_allclose(b.required, (np.array([100e3, 200e3]) * 1.03 + [8e3, 15e3]) / 0.95, rtol=1e-14)
    np.testing.assert_allclose(b.transmission_loss, b.required * 0.05, rtol=1e-12)
    np.testing.assert_allclose(b.margin, b.available - b.required, rtol=1e-14)
    bare = power_budget(100e3, None, None, 1.225)
    assert bare.required[()] == 100e3 and np.isnan(bare.available)


@pytest.mark.parametrize("engine_args", [{}, {"tail_rotor_share": 0.1}], ids=["tail-rotor-model", "tail-share"])
def test_power_required_equals_power_available_at_the_ceiling(case, engine_args):
    engine = case.engine if not engine_args else Engine(300e3, transmission_efficiency=0.95, **engine_args)
    tail = case.tail_rotor if not engine_args else None
    weights = np.array([1000.0, 1450.0, 1800.0])
    t_req = required_thrust(weights)
    atm = _atmosphere(case.flight)
    result = hover_ceiling(case.rotor, t_req, case.flight.omega, atm, engine, tail, case.options)
    assert list(result.status) == [POWER_LIMITED] * 3
    assert np.all(np.diff(result.altitude) < 0)  # heavier, lower
    assert np.all((result.altitude > 0) & (result.altitude < 20000))
    rho, sound = atm(result.altitude)
    check = trim_helicopter(case.rotor, t_req, 0.0, case.flight.omega, rho, sound, case.options, tail, engine)
    assert np.all(check.trimmed)
    np.testing.assert_allclose(check.power.required, engine.available(rho), rtol=1e-7)
    np.testing.assert_allclose(check.main.solution.performance.thrust, t_req, rtol=1e-8)
    # with n = 1 every power scales with density at a fixed C_T (Mach effects aside), so the
    # ceiling is reached at nearly the same thrust coefficient for every weight
    if engine.lapse_exponent == 1.0:
        ct = check.main.solution.performance.ct
        assert np.ptp(ct) / np.mean(ct) < 0.02
    # the result's own trim is at the ceiling
    np.testing.assert_allclose(result.trim.power.required, result.trim.power.available, rtol=1e-7)
    np.testing.assert_allclose(result.density, rho, rtol=1e-12)


def test_a_hot_day_lowers_the_ceiling_at_about_the_same_density(case, configs_dir):
    hot = load_study(configs_dir / "default.toml", isa_offset_c=20.0)
    t_req = required_thrust(1450.0)
    std = hover_ceiling(case.rotor, t_req, case.flight.omega, _atmosphere(case.flight), case.engine,
                        case.tail_rotor, case.options)
    warm = hover_ceiling(hot.rotor, t_req, hot.flight.omega, _atmosphere(hot.flight), hot.engine,
                         hot.tail_rotor, hot.options)
    assert warm.altitude[0] < std.altitude[0] - 300.0
    # power required and available both depend on density (Mach effects aside): same density altitude
    assert warm.density[0] == pytest.approx(std.density[0], rel=2e-3)


def test_no_hover_and_above_range(case):
    atm = _atmosphere(case.flight)
    heavy = hover_ceiling(case.rotor, required_thrust(2100.0), case.flight.omega, atm, case.engine,
                          case.tail_rotor, case.options)
    assert heavy.status[0] == NO_HOVER and np.isnan(heavy.altitude[0])
    assert heavy.trim.power.margin[0] < 0  # at the lowest altitude
    # an engine that does not lapse, a light load, no tail rotor: power and collective to spare at 20 km
    light = hover_ceiling(case.rotor, required_thrust(50.0), case.flight.omega, atm,
                          Engine(5e6, lapse_exponent=0.0), None, case.options)
    assert light.status[0] == ABOVE_RANGE and np.isnan(light.altitude[0])


def test_stall_limited_ceiling(case):
    """A huge engine: the rotors run out of collective before the power runs out."""
    atm = _atmosphere(case.flight)
    engine = Engine(5e6)
    t_req = required_thrust(1450.0)
    with_tail = hover_ceiling(case.rotor, t_req, case.flight.omega, atm, engine, case.tail_rotor, case.options)
    assert with_tail.status[0] == STALL_LIMITED_TAIL
    main_only = hover_ceiling(case.rotor, t_req, case.flight.omega, atm, engine, None, case.options)
    assert main_only.status[0] == STALL_LIMITED
    assert main_only.altitude[0] > with_tail.altitude[0]
    for result, tail in ((with_tail, case.tail_rotor), (main_only, None)):
        h = result.altitude[0]
        rho, sound = atm(np.array([h, h + 5.0]))
        trim = trim_helicopter(case.rotor, t_req, 0.0, case.flight.omega, rho, sound, case.options, tail, engine)
        assert trim.trimmed[0] and not trim.trimmed[1]  # trimmed at the ceiling, not 5 m above it
        assert trim.power.margin[0] > 0
