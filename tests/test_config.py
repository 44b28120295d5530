"""load_study: the bundled configs in SI units and radians, the override order
rotor file -> --flight file -> command line, and the twist conventions."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from helicalc.airfoil.polar import LinearPolar
from helicalc.config import ConfigError, load_study
from helicalc.resources import bundled_config
from helicalc.theory.bemt import CLASSICAL_CONTRACTION, solve

REPO_ROOT = Path(__file__).resolve().parents[1]
CONFIGS = REPO_ROOT / "configs"

RPM_TO_RAD_S = math.pi / 30.0


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


# ----------------------------------------------------------------------------- bundled files

def test_default_rotor_is_the_bundled_default_file():
    assert bundled_config("default").is_file()
    assert bundled_config("default").name == "default.toml"


def test_default_toml_in_si_units():
    case = load_study(CONFIGS / "default.toml")
    rotor, flight, opts = case.rotor, case.flight, case.options
    assert rotor.blades == 3
    assert rotor.radius == 4.9
    assert rotor.root_cutout == 0.9
    assert rotor.root_cutout_ratio == pytest.approx(0.9 / 4.9)
    np.testing.assert_allclose(rotor.chord_at([0.2, 0.5, 1.0]), 0.23)
    # tip_speed_m_s = 205 gives omega = V_tip / R [rad/s]
    assert flight.omega == pytest.approx(205.0 / 4.9, rel=1e-12)
    assert flight.omega * 30 / math.pi == pytest.approx(399.511, abs=1e-3)
    # degrees become radians at the edge
    assert flight.collective == pytest.approx(math.radians(8.0), rel=1e-12)
    assert flight.climb_rate == 0.0
    assert flight.altitude == 0.0
    assert flight.isa_offset == 0.0
    assert flight.density is None and flight.temperature is None
    # rectangular blade: sigma = b c / (pi R)
    assert rotor.solidity == pytest.approx(3 * 0.23 / (math.pi * 4.9), rel=1e-12)
    assert rotor.disc_area == pytest.approx(math.pi * 4.9**2)
    # linear twist -8 deg per unit r/R, zero at 0.75 R
    x = np.array([0.2, 0.5, 0.75, 0.9, 1.0])
    np.testing.assert_allclose(rotor.pitch_offset_at(x), np.radians(-8.0) * (x - 0.75), atol=1e-15)
    assert opts.stations == 100
    assert opts.tip_loss.name == "prandtl"
    assert opts.root_loss.name == "none"
    assert opts.swirl is True
    assert opts.contraction_ratio == pytest.approx(1 / math.sqrt(2), rel=1e-8)  # the file gives 0.70710678
    assert case.airfoil_label == "naca0012"
    assert case.flight_path is None


def test_caradonna_tung_toml_in_si_units():
    case = load_study(CONFIGS / "caradonna_tung.toml")
    rotor, flight = case.rotor, case.flight
    assert rotor.blades == 2
    assert rotor.radius == 1.143
    assert rotor.root_cutout == 0.19
    # rpm = 1250 gives omega = 1250 pi / 30 [rad/s]
    assert flight.omega == pytest.approx(1250 * RPM_TO_RAD_S, rel=1e-12)
    assert flight.omega == pytest.approx(130.899694, rel=1e-8)
    assert flight.collective == pytest.approx(math.radians(8.0), rel=1e-12)
    # solidity of the model rotor as published: 0.1061
    assert rotor.solidity == pytest.approx(2 * 0.1905 / (math.pi * 1.143), rel=1e-12)
    assert rotor.solidity == pytest.approx(0.1061, abs=5e-5)
    # untwisted
    np.testing.assert_allclose(rotor.pitch_offset_at(np.linspace(0.1, 1, 7)), 0.0, atol=1e-15)
    assert case.options.stations == 100
    # no contraction_ratio in the file: the classical k = 1/sqrt(2)
    assert case.options.contraction_ratio == pytest.approx(CLASSICAL_CONTRACTION)


TAPERED_X = [0.18, 0.40, 0.60, 0.80, 0.90, 1.00]
TAPERED_CHORD = [0.30, 0.30, 0.30, 0.30, 0.255, 0.21]
TAPERED_TWIST = [4.5, 2.5, 0.5, -1.8, -3.2, -5.0]


def _thrust_weighted_chord(xs, cs):
    """c_e = 3 int_0^1 c(x) x^2 dx, c piecewise linear through (xs, cs), held constant
    outside, integrated exactly segment by segment."""
    knots = [0.0] + list(xs) + [1.0]
    values = [cs[0]] + list(cs) + [cs[-1]]
    total = 0.0
    for a, b, ca, cb in zip(knots, knots[1:], values, values[1:]):
        if b <= a:
            continue
        q = (cb - ca) / (b - a)  # c = p + q x on [a, b]
        p = ca - q * a
        total += p * (b**3 - a**3) / 3 + q * (b**4 - a**4) / 4
    return 3 * total


def test_tapered_tabulated_toml_in_si_units():
    case = load_study(CONFIGS / "tapered_tabulated.toml")
    rotor, flight, opts = case.rotor, case.flight, case.options
    assert rotor.blades == 4
    assert rotor.radius == 5.5
    assert flight.omega == pytest.approx(360 * RPM_TO_RAD_S, rel=1e-12)
    assert flight.collective == pytest.approx(math.radians(9.0), rel=1e-12)
    assert flight.altitude == 1000.0
    # no [solver]: the defaults
    assert (opts.stations, opts.tip_loss.name, opts.root_loss.name, opts.swirl) == (100, "prandtl", "none", True)
    # chord: linear between the stations
    np.testing.assert_allclose(rotor.chord_at(TAPERED_X), TAPERED_CHORD, rtol=1e-12)
    assert rotor.chord_at(0.85) == pytest.approx(0.5 * (0.30 + 0.255))
    # thrust-weighted solidity sigma_e = b c_e / (pi R)
    c_e = _thrust_weighted_chord(TAPERED_X, TAPERED_CHORD)
    assert rotor.solidity == pytest.approx(4 * c_e / (math.pi * 5.5), rel=1e-6)
    # and it is below the root-chord solidity, since the blade tapers outboard
    assert rotor.solidity < 4 * 0.30 / (math.pi * 5.5)


def test_tabulated_twist_convention_theta_75_plus_twist_minus_twist_at_075():
    """theta(x) = theta_75 + twist(x) - twist(0.75), twist(0.75) interpolated linearly."""
    case = load_study(CONFIGS / "tapered_tabulated.toml")
    twist_075 = 0.5 + (0.75 - 0.60) / (0.80 - 0.60) * (-1.8 - 0.5)  # = -1.225 deg
    assert twist_075 == pytest.approx(-1.225)
    expected = np.radians(np.array(TAPERED_TWIST) - twist_075)
    np.testing.assert_allclose(case.rotor.pitch_offset_at(TAPERED_X), expected, atol=1e-14)
    assert case.rotor.pitch_offset_at(0.75) == pytest.approx(0.0, abs=1e-15)
    # so the pitch at 0.75 R is the collective, and at the tip it is 9 - 5 + 1.225 deg
    theta_tip = case.flight.collective + case.rotor.pitch_offset_at(1.0)
    assert math.degrees(theta_tip) == pytest.approx(9.0 - 5.0 + 1.225)


def test_tabulated_twist_reaches_the_solver():
    """At every converged station alpha + phi is the blade pitch theta(x)."""
    case = load_study(CONFIGS / "tapered_tabulated.toml", collective_deg=9.0)
    sol = solve(case.rotor, case.conditions(), case.options)
    assert bool(sol.converged[0])
    x = sol.spanwise.r_over_r
    theta = sol.spanwise.alpha[0] + sol.spanwise.inflow_angle[0]
    twist = np.interp(x, TAPERED_X, TAPERED_TWIST)
    twist_075 = np.interp(0.75, TAPERED_X, TAPERED_TWIST)
    np.testing.assert_allclose(theta, math.radians(9.0) + np.radians(twist - twist_075), atol=1e-9)


def test_linear_twist_convention_in_a_file(tmp_path):
    rotor = _write(tmp_path / "r.toml", """
[rotor]
blades = 2
radius_m = 2.0
chord_m = 0.1
twist_deg = -10.0
rpm = 1000
[flight]
collective_deg = 6.0
""")
    case = load_study(rotor)
    x = np.linspace(0.0, 1.0, 11)
    theta = case.flight.collective + case.rotor.pitch_offset_at(x)
    np.testing.assert_allclose(np.degrees(theta), 6.0 + (x - 0.75) * -10.0, atol=1e-12)


def test_tabulated_chord_with_scalar_linear_twist(tmp_path):
    """distribution.chord_m with the top-level linear twist_deg: both conventions together."""
    rotor = _write(tmp_path / "r.toml", """
[rotor]
blades = 3
radius_m = 3.0
root_cutout_m = 0.6
twist_deg = -6.0
rpm = 500
[rotor.distribution]
r_over_R = [0.2, 1.0]
chord_m = [0.2, 0.1]
[flight]
collective_deg = 7.0
""")
    case = load_study(rotor)
    assert case.rotor.chord_at(0.6) == pytest.approx(0.15)
    assert case.rotor.pitch_offset_at(1.0) == pytest.approx(math.radians(-6.0 * 0.25))


def test_linear_airfoil_table(tmp_path):
    rotor = _write(tmp_path / "r.toml", """
[rotor]
blades = 2
radius_m = 1.0
chord_m = 0.1
rpm = 1000
airfoil = { model = "linear", lift_slope_per_rad = 5.73, cl_max = 1.1, cd0 = 0.0081, cd1 = -0.0216, cd2 = 0.4 }
[flight]
collective_deg = 8.0
""")
    case = load_study(rotor)
    polar = case.rotor.polar
    assert isinstance(polar, LinearPolar)
    assert (polar.lift_slope, polar.cl_max, polar.cd0, polar.cd1, polar.cd2) == (5.73, 1.1, 0.0081, -0.0216, 0.4)
    assert polar.compressibility == "none"
    assert case.airfoil_label.startswith("linear")


_SMALL_ROTOR = """
[rotor]
blades = 2
radius_m = 1.0
chord_m = 0.1
rpm = 1000
{extra}
[flight]
collective_deg = 8.0
"""


def test_thin_airfoil_defaults_and_overrides(tmp_path):
    case = load_study(_write(tmp_path / "r.toml", _SMALL_ROTOR.format(extra='airfoil = { model = "thin-airfoil" }')))
    polar = case.rotor.polar
    assert (polar.lift_slope, polar.cl_max, polar.cd0, polar.cd1, polar.cd2) == (2 * math.pi, 1.2, 0.01, 0.0, 0.0)
    assert (polar.compressibility, polar.thickness) == ("compressible-stall", 0.12)
    given = 'airfoil = { model = "thin-airfoil", cd0 = 0.008, compressibility = "none" }'
    polar = load_study(_write(tmp_path / "s.toml", _SMALL_ROTOR.format(extra=given))).rotor.polar
    assert (polar.cd0, polar.compressibility) == (0.008, "none")


def test_rotor_compressibility_overrides_a_single_mach_table(tmp_path):
    bundled = load_study(_write(tmp_path / "a.toml", _SMALL_ROTOR.format(extra='airfoil = "naca0012"')))
    assert bundled.rotor.polar.compressibility == "compressible-stall"
    text = _SMALL_ROTOR.format(extra='airfoil = "naca0012"\ncompressibility = "karman-tsien"')
    overridden = load_study(_write(tmp_path / "b.toml", text))
    assert overridden.rotor.polar.compressibility == "karman-tsien"
    np.testing.assert_array_equal(overridden.rotor.polar.cl, bundled.rotor.polar.cl)  # same measured table


def test_rotor_compressibility_refused_for_a_table_with_a_mach_dimension(tmp_path):
    shutil.copy(REPO_ROOT / "tests" / "data" / "c81_format_sample.c81", tmp_path / "multi.c81")
    text = _SMALL_ROTOR.format(extra='airfoil = "multi.c81"\ncompressibility = "prandtl-glauert"')
    with pytest.raises(ConfigError) as info:
        load_study(_write(tmp_path / "r.toml", text))
    assert info.value.key == "rotor.compressibility" and "Mach dimension" in info.value.message


def test_airfoil_path_is_relative_to_the_rotor_file(tmp_path, monkeypatch):
    folder = tmp_path / "project"
    folder.mkdir()
    shutil.copy(REPO_ROOT / "polars" / "naca0012.csv", folder / "my_section.csv")
    rotor = _write(folder / "r.toml", """
[rotor]
blades = 2
radius_m = 1.0
chord_m = 0.1
rpm = 1000
airfoil = "my_section.csv"
[flight]
collective_deg = 8.0
""")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    case = load_study(rotor)
    cl, _ = case.rotor.polar.coefficients(np.radians(4.0), 0.3)
    assert 0.2 < float(cl) < 0.7


def test_tip_speed_and_rpm_give_the_same_omega(tmp_path):
    body = "[rotor]\nblades = 2\nradius_m = 2.0\nchord_m = 0.1\n{speed}\n[flight]\ncollective_deg = 5.0\n"
    by_rpm = load_study(_write(tmp_path / "a.toml", body.format(speed="rpm = 955.0")))
    by_tip = load_study(_write(tmp_path / "b.toml", body.format(speed=f"tip_speed_m_s = {955.0 * math.pi / 30 * 2.0!r}")))
    assert by_rpm.flight.omega == pytest.approx(by_tip.flight.omega, rel=1e-12)


def test_atmosphere_keys_in_si(tmp_path):
    rotor = _write(tmp_path / "r.toml", """
[rotor]
blades = 2
radius_m = 1.0
chord_m = 0.1
rpm = 1000
[flight]
collective_deg = 5.0
climb_rate_m_s = -2.5
altitude_m = 1500.0
isa_offset_c = 20.0
density_kg_m3 = 1.1
temperature_c = 15.0
""")
    f = load_study(rotor).flight
    assert f.climb_rate == -2.5
    assert f.altitude == 1500.0
    assert f.isa_offset == 20.0
    assert f.density == 1.1
    assert f.temperature == pytest.approx(288.15)  # Celsius to kelvin


# ----------------------------------------------------------------------------- override order

ROTOR_WITH_FLIGHT = """
[rotor]
blades = 2
radius_m = 2.0
chord_m = 0.15
tip_speed_m_s = 180.0
[flight]
collective_deg = 5.0
climb_rate_m_s = 1.0
altitude_m = 100.0
isa_offset_c = 10.0
[solver]
stations = 40
tip_loss = "none"
swirl = false
"""

FLIGHT_FILE = """
[flight]
collective_deg = 7.0
altitude_m = 2000.0
[solver]
stations = 60
"""


@pytest.fixture
def layered(tmp_path):
    return _write(tmp_path / "rotor.toml", ROTOR_WITH_FLIGHT), _write(tmp_path / "flight.toml", FLIGHT_FILE)


def test_rotor_file_alone(layered):
    rotor, _ = layered
    case = load_study(rotor)
    f = case.flight
    assert f.collective == pytest.approx(math.radians(5.0))
    assert (f.climb_rate, f.altitude, f.isa_offset) == (1.0, 100.0, 10.0)
    assert f.omega == pytest.approx(180.0 / 2.0)
    assert (case.options.stations, case.options.tip_loss.name, case.options.swirl) == (40, "none", False)


def test_flight_file_overrides_rotor_file_key_by_key(layered):
    rotor, flight = layered
    case = load_study(rotor, flight)
    f = case.flight
    assert f.collective == pytest.approx(math.radians(7.0))  # from the flight file
    assert f.altitude == 2000.0  # from the flight file
    assert f.climb_rate == 1.0  # not in the flight file: kept from the rotor file
    assert f.isa_offset == 10.0
    assert case.options.stations == 60  # flight file's [solver] wins
    assert case.options.tip_loss.name == "none"  # kept from the rotor file
    assert case.flight_path == flight


def test_command_line_overrides_both_files(layered):
    rotor, flight = layered
    case = load_study(
        rotor, flight,
        collective_deg=9.0, climb_rate_m_s=-3.0, altitude_m=None, rpm=600.0,
        stations=80, tip_loss="prandtl", swirl=None,
    )
    f = case.flight
    assert f.collective == pytest.approx(math.radians(9.0))
    assert f.climb_rate == -3.0
    assert f.altitude == 2000.0  # None means "not given": the flight file's value stays
    assert f.omega == pytest.approx(600.0 * RPM_TO_RAD_S)  # --rpm beats the file's tip speed
    assert case.options.stations == 80
    assert case.options.tip_loss.name == "prandtl"
    assert case.options.swirl is False  # not overridden


def test_command_line_overrides_without_flight_file(layered):
    rotor, _ = layered
    case = load_study(rotor, None, altitude_m=500.0, isa_offset_c=-5.0)
    f = case.flight
    assert f.collective == pytest.approx(math.radians(5.0))
    assert (f.altitude, f.isa_offset) == (500.0, -5.0)


def test_flight_file_supplies_a_missing_collective(tmp_path):
    rotor = _write(tmp_path / "r.toml", "[rotor]\nblades = 2\nradius_m = 1.0\nchord_m = 0.1\nrpm = 1000\n")
    flight = _write(tmp_path / "f.toml", "[flight]\ncollective_deg = 4.0\n")
    assert load_study(rotor, flight).flight.collective == pytest.approx(math.radians(4.0))
    assert load_study(rotor, collective_deg=3.0).flight.collective == pytest.approx(math.radians(3.0))


def test_missing_collective_names_the_key_and_the_last_file(tmp_path):
    # a study needs no collective (trim finds it); solving at the base condition does
    rotor = _write(tmp_path / "r.toml", "[rotor]\nblades = 2\nradius_m = 1.0\nchord_m = 0.1\nrpm = 1000\n")
    flight = _write(tmp_path / "f.toml", "[flight]\naltitude_m = 10.0\n")
    study = load_study(rotor)
    assert study.flight.collective is None
    with pytest.raises(ConfigError) as info:
        study.conditions()
    assert info.value.key == "flight.collective_deg"
    assert info.value.path == rotor
    with pytest.raises(ConfigError) as info:
        load_study(rotor, flight).conditions()
    assert info.value.path == flight
    assert "--collective" in str(info.value)


@pytest.mark.parametrize(
    "overrides, solver, key",
    [
        ({"collective_deg": 60.0}, None, "collective_deg"),
        ({"climb_rate_m_s": float("nan")}, None, "climb_rate_m_s"),
        ({"altitude_m": 1e6}, None, "altitude_m"),
        ({"isa_offset_c": 200.0}, None, "isa_offset_c"),
        ({"rpm": -1.0}, None, "rpm"),
        ({"rpm": float("inf")}, None, "rpm"),
        ({"rpm": 200100.0}, None, "rpm"),
        (None, {"stations": 2}, "stations"),
    ],
)
def test_bad_override_values_name_the_key(layered, overrides, solver, key):
    """An override is checked by the same schema as the files and named by its key (the
    command line names its option instead: tests/test_cli.py)."""
    rotor, _ = layered
    with pytest.raises(ConfigError) as info:
        load_study(rotor, None, **(overrides or {}), **(solver or {}))
    assert info.value.key == key
    assert info.value.path is None
    assert str(info.value).startswith(f"{key}: ")


def test_config_error_message_is_file_key_message(tmp_path):
    rotor = _write(tmp_path / "r.toml", "[rotor]\nblades = 0\nradius_m = 1.0\nchord_m = 0.1\nrpm = 1000\n")
    with pytest.raises(ConfigError) as info:
        load_study(rotor)
    err = info.value
    assert err.key == "rotor.blades"
    assert str(err) == f"{rotor}: rotor.blades: {err.message}"
    assert ">= 1" in err.message
    assert "\n" not in str(err)


@pytest.mark.parametrize("collective_deg", [6.0, -28.5, 10.6])
def test_a_base_collective_is_converted_once(collective_deg):
    """The base collective reaches the physics as radians(value) and the records as the value:
    the same bits as the same collective swept, and no round trip through degrees (for these
    values radians(degrees(radians(x))) != radians(x), and degrees(radians(x)) != x)."""
    import helicalc

    assert math.radians(math.degrees(math.radians(collective_deg))) != math.radians(collective_deg)
    base = helicalc.solve(helicalc.load("default", collective_deg=collective_deg))
    swept = helicalc.solve(helicalc.load("default"), collective_deg=[collective_deg])
    assert np.array_equal(base.thrust_n, swept.thrust_n)
    assert base.rows()[0]["collective_deg"] == collective_deg


def test_an_active_root_loss_needs_a_root_cutout(tmp_path):
    """solver.root_loss = "prandtl" on a blade from the hub is refused, naming the key; "none"
    (F = 1) needs no cutout."""
    path = _write(tmp_path / "r.toml", _SMALL_ROTOR.format(extra="") + '[solver]\nroot_loss = "prandtl"\n')
    with pytest.raises(ConfigError) as info:
        load_study(path)
    assert info.value.key == "solver.root_loss" and '"prandtl" needs rotor.root_cutout_m > 0' in str(info.value)
    path = _write(tmp_path / "s.toml", _SMALL_ROTOR.format(extra="") + '[solver]\nroot_loss = "none"\n')
    assert load_study(path).options.root_loss.name == "none"


def test_the_thrust_bound_is_the_weight_of_the_heaviest_mass():
    from helicalc.atmosphere import GRAVITY
    from helicalc.config.schema import MAX_MASS_KG, MAX_THRUST_N

    assert MAX_MASS_KG * GRAVITY <= MAX_THRUST_N < 1.05 * MAX_MASS_KG * GRAVITY
