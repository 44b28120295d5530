"""Tail rotor (helicalc.performance.tail): its thrust times its arm balances the main-rotor torque."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helicalc.atmosphere import isa
from helicalc.config import load_study
from helicalc.performance.helicopter import trim_helicopter
from helicalc.performance.power import Engine
from helicalc.performance.tail import TailRotor, anti_torque_thrust, trim_tail_rotor
from helicalc.performance.trim import BEYOND_STALL, NOT_SOLVED, TRIMMED, required_thrust
from helicalc.results import OperatingConditions
from helicalc.theory.bemt import solve


@pytest.fixture(scope="module")
def case(configs_dir):
    return load_study(configs_dir / "default.toml")


def test_bundled_tail_rotor_is_loaded_in_si(case):
    tail = case.tail_rotor
    assert tail is not None
    assert tail.arm == 5.9
    assert tail.gear_ratio == 5.97 and tail.omega is None
    assert tail.rotor.radius == 0.8 and tail.rotor.blades == 2
    assert tail.rotor.root_cutout == 0.15
    np.testing.assert_allclose(tail.rotor.twist, 0.0)
    assert float(tail.speed(case.flight.omega)) == pytest.approx(5.97 * case.flight.omega, rel=1e-15)


def test_tail_thrust_times_arm_equals_main_rotor_torque(case):
    # the heaviest point is near the tail rotor's limit at 3000 m (its stall falls with its
    # tip Mach number, the compressible-stall section model)
    weights = np.array([800.0, 1450.0, 1900.0])
    altitudes = np.array([0.0, 1500.0, 3000.0])
    atm = isa(altitudes)
    result = trim_helicopter(case.rotor, required_thrust(weights), 0.0, case.flight.omega, atm.density,
                             atm.speed_of_sound, case.options, case.tail_rotor)
    assert np.all(result.trimmed)
    q_main = result.main.solution.performance.torque
    t_tail = result.tail.solution.performance.thrust
    np.testing.assert_allclose(t_tail * case.tail_rotor.arm, q_main, rtol=1e-8)
    # an independent BEMT solve of the tail rotor at its trimmed collective gives the same
    omega_tr = case.tail_rotor.speed(case.flight.omega)
    cond = OperatingConditions.broadcast(result.tail.collective, 0.0, omega_tr, atm.density, atm.speed_of_sound)
    check = solve(case.tail_rotor.rotor, cond, case.options)
    np.testing.assert_allclose(check.performance.thrust * case.tail_rotor.arm, q_main, rtol=1e-8)
    # and its power is the one added to the budget
    np.testing.assert_allclose(result.power.tail_rotor, check.performance.power, rtol=1e-8)
    np.testing.assert_allclose(result.power.required,
                               result.power.main_rotor + check.performance.power, rtol=1e-12)


def test_tail_rotor_power_is_a_plausible_share(case):
    """Not pinned: the bundled tail rotor takes some per cent of the main-rotor power in hover."""
    atm = isa(0.0)
    result = trim_helicopter(case.rotor, required_thrust(1450.0), 0.0, case.flight.omega, atm.density,
                             atm.speed_of_sound, case.options, case.tail_rotor)
    share = result.power.tail_rotor[0] / result.power.main_rotor[0]
    assert 0.02 < share < 0.2


def test_fixed_rpm_tail_rotor(case):
    tail = TailRotor(rotor=case.tail_rotor.rotor, arm=6.0, omega=2400 * math.pi / 30)
    np.testing.assert_allclose(tail.speed(np.array([40.0, 45.0])), 2400 * math.pi / 30)
    atm = isa(0.0)
    trim = trim_tail_rotor(tail, [3000.0, np.nan], 40.0, atm.density, atm.speed_of_sound, case.options)
    assert list(trim.status) == [TRIMMED, NOT_SOLVED]
    assert trim.solution.performance.thrust[0] * 6.0 == pytest.approx(3000.0, rel=1e-8)


def test_tail_rotor_that_cannot_balance_the_torque(case):
    atm = isa(0.0)
    # 3200 kg: the main rotor still trims at sea level, its torque is beyond the tail rotor
    result = trim_helicopter(case.rotor, required_thrust(3200.0), 0.0, case.flight.omega, atm.density,
                             atm.speed_of_sound, case.options, case.tail_rotor)
    assert result.main.status[0] == TRIMMED
    assert result.tail.status[0] == BEYOND_STALL
    assert result.status[0] == "tail rotor " + BEYOND_STALL
    assert not result.trimmed[0]
    assert result.tail.max_thrust[0] < anti_torque_thrust(result.main.solution.performance.torque[0],
                                                          case.tail_rotor.arm)


def test_share_replaces_a_tail_rotor_model(case):
    atm = isa(0.0)
    engine = Engine(300e3, tail_rotor_share=0.1, transmission_efficiency=0.9, accessory_share=0.05)
    result = trim_helicopter(case.rotor, required_thrust(1450.0), 0.0, case.flight.omega, atm.density,
                             atm.speed_of_sound, case.options, None, engine)
    p = result.power
    assert result.tail is None
    assert p.tail_rotor[0] == pytest.approx(0.1 * p.main_rotor[0], rel=1e-15)
    assert p.required[0] == pytest.approx(p.main_rotor[0] * 1.15 / 0.9, rel=1e-12)


def test_tail_rotor_table_variants(tmp_path, configs_dir):
    base = (configs_dir / "caradonna_tung.toml").read_text(encoding="utf-8")
    path = tmp_path / "rotor.toml"
    path.write_text(base + "\n[tail_rotor]\nblades = 4\nradius_m = 0.25\nchord_m = 0.04\narm_m = 1.5\n"
                    "tip_speed_m_s = 150.0\ntwist_deg = -4.0\n", encoding="utf-8")
    case = load_study(path)
    assert case.tail_rotor.omega == pytest.approx(150.0 / 0.25)
    assert case.tail_rotor.rotor.pitch_offset_at(1.0) == pytest.approx(math.radians(-1.0))
    assert case.engine is None
