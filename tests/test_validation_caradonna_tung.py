"""helicalc against Caradonna & Tung (1981), NASA TM-81232: C_T at 8 deg, four tip Mach numbers.

The measured values come from integrated blade pressures (tests/data/README.md).
helicalc's predictions are pinned: a change to the physics that moves them
fails here with the old and new values. The gap to the measurement (BEMT
25-45% high) is explained in docs/validation.md: the tip vortex of each blade
passes close under the following one on this two-bladed, aspect-ratio-6
rotor, loading it with downwash that annulus momentum theory spreads evenly;
and Prandtl-Glauert (which the compressible-stall rule keeps on the attached
lift) raises C_L with Mach number where the test shows almost no change. No
factor is tuned to close it.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from helicalc.config import load_study
from helicalc.resources import data_dir
from helicalc.theory.bemt import solve

DATA = Path(__file__).parent / "data"

# helicalc's C_T with configs/caradonna_tung.toml (root cutout 0.19 m, Prandtl tip
# loss, swirl, bundled NACA 0012 with its compressible-stall rule), 100 stations. With
# Prandtl-Glauert on the whole table they were 0.0058902, 0.0061108, 0.0064852, 0.0067801:
# at 8 deg the sections are attached, so only the tip's lowered C_Lmax and the wave drag
# (through the swirl and inflow) move C_T, by -0.03 % at 2250 and -0.2 % at 2500 rpm.
PINNED_CT = {1250: 0.0058902, 1750: 0.0061108, 2250: 0.0064830, 2500: 0.0067664}
# Pin tolerance: the solver is deterministic to ~1e-12; 1e-4 relative leaves room for
# platform round-off in numpy's transcendental functions and nothing else.
PIN_RTOL = 1e-4


def _read(name):
    with open(DATA / name, encoding="utf-8") as handle:
        rows = [line for line in handle if not line.startswith("#")]
    return list(csv.DictReader(rows))


@pytest.fixture(scope="module")
def case():
    return load_study(data_dir("configs") / "caradonna_tung.toml")


def test_ct_at_four_tip_mach_numbers_side_by_side(case):
    measured = _read("caradonna_tung_ct_8deg.csv")
    rpm = np.array([float(r["rpm"]) for r in measured])
    ct_measured = np.array([float(r["CT"]) for r in measured])
    mach_measured = np.array([float(r["M_tip"]) for r in measured])
    solution = solve(case.rotor, case.conditions(omega=rpm * np.pi / 30), case.options)
    assert solution.all_converged
    perf = solution.performance
    # the test's own tip Mach numbers are reproduced by ISA sea level within 1%: the
    # chamber temperature varied from run to run (the four M_tip / rpm ratios differ by 0.8%)
    np.testing.assert_allclose(perf.tip_mach, mach_measured, rtol=1e-2)
    for r, ct in zip(rpm, perf.ct):
        assert ct == pytest.approx(PINNED_CT[int(r)], rel=PIN_RTOL), f"{r:.0f} rpm: pinned {PINNED_CT[int(r)]}, now {ct:.7f}"
    # the documented gap: BEMT over-predicts this rotor by 25-45%, growing with Mach number
    ratio = perf.ct / ct_measured
    assert np.all((ratio > 1.2) & (ratio < 1.5)), ratio
    assert np.all(np.diff(ratio) > 0)


def test_section_lift_at_1250_rpm_is_over_predicted_evenly(case):
    measured = _read("caradonna_tung_cl_8deg_1250rpm.csv")
    x = np.array([float(r["r_over_R"]) for r in measured])
    cl_measured = np.array([float(r["cl"]) for r in measured])
    solution = solve(case.rotor, case.conditions(), case.options)
    cl = np.interp(x, solution.spanwise.r_over_r, solution.spanwise.cl[0])
    # the shape along the span is right (peak near 0.9 R, fall at the tip) while the level is
    # 20-35% high: the same gap as C_T (docs/validation.md)
    ratio = cl / cl_measured
    assert np.all((ratio > 1.15) & (ratio < 1.4)), ratio
    assert np.argmax(cl) in (2, 3) and np.argmax(cl_measured) == 3
    assert cl[-1] < cl[-2]
