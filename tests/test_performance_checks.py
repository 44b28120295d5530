"""Design checks (helicalc.performance.checks) against the notes' design-features table."""

from __future__ import annotations

import math

import pytest

from helicalc.atmosphere import GRAVITY
from helicalc.config import load_study
from helicalc.performance.checks import (
    HORSEPOWER,
    design_checks,
    design_warnings,
    taper_ratio,
    twist_rate,
)
from helicalc.theory.bemt import solve


def _hover(case):
    return solve(case.rotor, case.conditions(climb_rate=0.0), case.options)


def _by_key(checks):
    return {c.key: c for c in checks}


@pytest.fixture(scope="module")
def default(configs_dir):
    case = load_study(configs_dir / "default.toml")
    return case, _hover(case)


def test_bundled_rotor_is_typical_everywhere(default):
    case, sol = default
    checks = design_checks(case, sol)
    assert [c.key for c in checks if not c.ok] == []
    assert design_warnings(case, sol) == []


def test_values_are_the_documented_readings(default):
    case, sol = default
    c = _by_key(design_checks(case, sol))
    perf = sol.performance
    assert c["disc_loading_kg_m2"].value == pytest.approx(perf.thrust[0] / GRAVITY / case.rotor.disc_area)
    assert c["mean_cl"].value == pytest.approx(6 * perf.ct_over_sigma[0])
    assert c["power_loading_kg_hp"].value == pytest.approx(perf.thrust[0] / GRAVITY / (perf.power[0] / HORSEPOWER))
    assert c["twist_deg"].value == pytest.approx(-8.0)
    assert c["taper_ratio"].value == 1.0
    assert c["collective_deg"].value == pytest.approx(8.0)
    assert c["tip_speed_m_s"].value == pytest.approx(205.0)
    assert c["solidity"].value == pytest.approx(3 * 0.23 / (math.pi * 4.9))
    # a known weight replaces thrust / g
    c2 = _by_key(design_checks(case, sol, weight_kg=1000.0))
    assert c2["disc_loading_kg_m2"].value == pytest.approx(1000.0 / case.rotor.disc_area)


def test_tabulated_planform(configs_dir):
    case = load_study(configs_dir / "tapered_tabulated.toml")
    assert taper_ratio(case.rotor) == pytest.approx(0.7)
    x0 = case.rotor.root_cutout_ratio
    expected = (case.rotor.pitch_offset_at(1.0) - case.rotor.pitch_offset_at(x0)) / (1 - x0)
    assert twist_rate(case.rotor) == pytest.approx(expected)
    c = _by_key(design_checks(case, _hover(case)))
    assert c["taper_ratio"].ok


OUT_OF_RANGE = """
[rotor]
name = "odd rotor"
blades = 8
radius_m = 3.0
root_cutout_m = 0.3
tip_speed_m_s = 240.0
airfoil = "naca0012"
[rotor.distribution]
r_over_R = [0.1, 1.0]
chord_m = [0.2, 0.18]
twist_deg = [0.0, -2.0]
[flight]
collective_deg = 14.0
"""


def test_out_of_range_inputs_are_flagged(tmp_path):
    path = tmp_path / "odd.toml"
    path.write_text(OUT_OF_RANGE, encoding="utf-8")
    case = load_study(path)
    sol = _hover(case)
    c = _by_key(design_checks(case, sol))
    flagged = {k for k, v in c.items() if v.outside}
    assert {"blades", "taper_ratio", "twist_deg", "collective_deg", "tip_speed_m_s", "solidity"} <= flagged
    warnings = design_warnings(case, sol)
    assert len(warnings) == len(flagged)
    blade_line = next(w for w in warnings if w.startswith("design check: blades"))
    assert "8" in blade_line and "2 to 6" in blade_line and "item 4" in blade_line


def test_unconverged_point_gives_no_warnings(default):
    import dataclasses

    import numpy as np

    case, sol = default
    broken = dataclasses.replace(sol, converged=np.array([False]))
    assert design_warnings(case, broken) == []
