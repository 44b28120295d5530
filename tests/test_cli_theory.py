"""The theory commands (helicalc/commands/theory.py) through the installed console script:
momentum, bet, states; and sweep into descent.

Each test runs the real ``helicalc`` next to the interpreter (tests/conftest.py) and checks
its numbers against the library functions it should be printing, so a wiring mistake (wrong
density, wrong branch, wrong column) fails here.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import shutil
import sys

import numpy as np
import pytest

from helicalc.atmosphere import GRAVITY
from helicalc.config import load_study
from helicalc.resources import bundled_config
from helicalc.theory import blade_element, descent, momentum
from helicalc.theory.bemt import solve


def test_console_script_is_the_installed_one():
    assert shutil.which("helicalc", path=os.path.dirname(sys.executable))


@pytest.fixture(scope="module")
def case():
    return load_study(bundled_config("default"))


# ----------------------------------------------------------------------------- momentum


def test_momentum_json_matches_the_library(run_helicalc, case):
    res = run_helicalc("momentum", "--weight-kg", "1200", "--vz", "-30:10:5", "--power-w", "150000", "--json")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    s = data["summary"]
    thrust = 1200 * GRAVITY
    rho = float(case.conditions().density[0])
    area = case.rotor.disc_area
    v_h = math.sqrt(thrust / (2 * rho * area))
    assert s["thrust_n"] == pytest.approx(thrust, rel=1e-15)
    assert s["hover_induced_velocity_m_s"] == pytest.approx(v_h, rel=1e-14)
    assert s["ideal_hover_power_w"] == pytest.approx(thrust * v_h, rel=1e-14)
    assert s["figure_of_merit"] == pytest.approx(thrust * v_h / 150000, rel=1e-14)
    assert s["disc_loading_kg_m2"] == pytest.approx(1200 / area, rel=1e-14)
    assert s["power_loading_kg_hp"] == pytest.approx(1200 / (150000 / 745.69987), rel=1e-12)
    points = data["points"]
    vz = np.array([p["climb_rate_m_s"] for p in points])
    assert vz.tolist() == [-30.0, -25.0, -20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0]
    vi = np.array([p["induced_velocity_m_s"] for p in points])
    assert vi == pytest.approx(momentum.axial_induced_velocity(vz, v_h), rel=1e-14)
    assert [p["branch"] for p in points] == momentum.axial_branch(vz, v_h).tolist()
    assert [p["flow_state"] for p in points] == descent.flow_state(vz, thrust, v_h).tolist()
    # -15 m/s is V_z / v_h = -1.88: past the notes' 180 %, yet momentum theory has no
    # solution there (it needs -2): labelled windmill brake, flagged empirical
    p15 = points[3]
    assert p15["flow_state"] == "windmill brake" and p15["momentum_valid"] is False
    assert all(p["momentum_valid"] for p in points if p["branch"] != "empirical")
    assert [p["ideal_power_w"] < 0 for p in points[:4]] == [True] * 4  # energy from the air


def test_momentum_csv_and_table(run_helicalc):
    res = run_helicalc("momentum", "--thrust-n", "10000", "--vz", "-20:0:10", "--csv", "-")
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert [r["branch"] for r in rows] == ["windmill brake", "empirical", "climb"]
    assert rows[1]["momentum_valid"] == "false"
    table = run_helicalc("momentum", "--thrust-n", "10000")
    assert table.returncode == 0, table.stderr
    assert "v_h" in table.stdout and "figure of merit" not in table.stdout  # no power given


@pytest.mark.parametrize(
    "args, code",
    [((), 2), (("--weight-kg", "1000", "--thrust-n", "9000"), 2), (("--weight-kg", "-5"), 1),
     (("--thrust-n", "0"), 1), (("--weight-kg", "1000", "--power-w", "nan"), 1),
     (("--weight-kg", "1000", "--vz", "5:1"), 2), (("--weight-kg", "1000", "--vz", "1e300"), 1)],
    ids=["neither", "both", "negative", "zero", "nan-power", "bad-range", "vz-beyond-limit"],
)
def test_momentum_bad_options(run_helicalc_inprocess, args, code):
    """Missing or conflicting options and malformed ranges are usage errors (2); numbers
    outside their limits bad input (1), one line naming the option."""
    res = run_helicalc_inprocess("momentum", *args)
    assert res.returncode == code, (res.stdout, res.stderr)
    assert "Traceback" not in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr


# ----------------------------------------------------------------------------- bet


def _bet_rows(stdout):
    data = json.loads(stdout)
    return data, {r["quantity"].split(" (")[0]: r for r in data["rows"]}


def test_bet_thrust_from_tip_pitch(run_helicalc, case):
    res = run_helicalc("bet", "--json")
    assert res.returncode == 0, res.stderr
    data, rows = _bet_rows(res.stdout)
    sigma, a = data["inputs"]["solidity"], data["inputs"]["lift_slope_per_rad"]
    assert sigma == pytest.approx(case.rotor.solidity, rel=1e-15)
    theta_t = 0.75 * case.flight.collective  # ideal twist with the rotor's pitch at 0.75 R
    assert rows["tip pitch theta_t"]["simple_bet"] == pytest.approx(math.degrees(theta_t), rel=1e-14)
    ct = float(blade_element.thrust_coefficient(theta_t, sigma, a))
    assert rows["C_T"]["simple_bet"] == pytest.approx(ct, rel=1e-14)
    assert rows["inflow ratio"]["simple_bet"] == pytest.approx(math.sqrt(ct / 2), rel=1e-12)
    bemt = solve(case.rotor, case.conditions(climb_rate=0.0), case.options)
    assert rows["C_T"]["bemt"] == pytest.approx(bemt.performance.ct[0], rel=1e-12)
    assert rows["C_T"]["difference_pct"] == pytest.approx(100 * (bemt.performance.ct[0] / ct - 1), rel=1e-9)
    # what the simplifications cost on this rotor: the real one lifts 15 % less (tip loss,
    # linear not ideal twist, root cutout) and needs profile power the simple theory ignores
    assert -20 < rows["C_T"]["difference_pct"] < -10
    assert rows["figure of merit"]["simple_bet"] == 1.0 and rows["figure of merit"]["bemt"] < 0.8


def test_bet_tip_pitch_for_a_weight(run_helicalc, case):
    res = run_helicalc("bet", "--weight-kg", "1300", "--json")
    assert res.returncode == 0, res.stderr
    data, rows = _bet_rows(res.stdout)
    sigma, a = data["inputs"]["solidity"], data["inputs"]["lift_slope_per_rad"]
    cond = case.conditions(climb_rate=0.0)
    ct = 1300 * GRAVITY / (cond.density[0] * case.rotor.disc_area * (cond.omega[0] * case.rotor.radius) ** 2)
    assert rows["C_T"]["simple_bet"] == pytest.approx(ct, rel=1e-14)
    theta_t = float(blade_element.tip_pitch(ct, sigma, a))
    assert rows["tip pitch theta_t"]["simple_bet"] == pytest.approx(math.degrees(theta_t), rel=1e-12)
    # the combined theory was trimmed to the same thrust, at its own collective
    assert rows["thrust"]["bemt"] == pytest.approx(1300 * GRAVITY, rel=1e-7)
    coll = math.radians(rows["collective theta_75"]["bemt"])
    check = solve(case.rotor, case.conditions(collective=coll, climb_rate=0.0), case.options)
    assert check.performance.thrust[0] == pytest.approx(1300 * GRAVITY, rel=1e-7)


def test_bet_weight_beyond_the_rotor(run_helicalc):
    res = run_helicalc("bet", "--weight-kg", "100000", "--csv", "-")
    assert res.returncode == 3, res.stderr
    assert "cannot lift" in res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert rows[0]["simple_bet"] != "" and rows[0]["bemt"] == ""


# ----------------------------------------------------------------------------- states


def test_states_table_is_fig9(run_helicalc):
    res = run_helicalc("states", "--weight-kg", "1200", "--csv", "-")
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    x = np.array([float(r["climb_ratio"]) for r in rows])
    assert x == pytest.approx(np.round(np.arange(-3.0, 1.0001, 0.1), 12), abs=1e-12)
    e = np.array([float(r["induced_ratio"]) for r in rows])
    assert e == pytest.approx(momentum.axial_induced_velocity(x, 1.0), rel=1e-14)
    assert [r["flow_state"] for r in rows] == descent.state_of_ratio(x).tolist()
    assert {r["flow_state"] for r in rows} == set(descent.FLOW_STATES)
    assert [r["momentum_valid"] == "true" for r in rows] == descent.momentum_valid_ratio(x).tolist()


def test_states_measured_comparison(run_helicalc):
    res = run_helicalc("states", "--measured", "--json")
    assert res.returncode == 0, res.stderr
    points = json.loads(res.stdout)["points"]
    from helicalc.validation.loader import castles_gray_run4

    data = castles_gray_run4()
    assert [p["descent_ratio"] for p in points] == data["descent_ratio"].tolist()
    assert points[0]["measured_thrust"] == 1.05 and points[0]["measured_torque"] is None
    inside = [p for p in points if p["descent_ratio"] < 2]
    for p in inside:
        assert p["curve"] == pytest.approx(float(descent.empirical_induced_ratio(-p["descent_ratio"])), rel=1e-14)


def test_states_plot(run_helicalc, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "states.png"
    res = run_helicalc("states", "--plot", out)
    assert res.returncode == 0, res.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_states_plot_without_matplotlib(run_helicalc_inprocess, monkeypatch, tmp_path):
    # The plot extra is optional: without it --plot says how to install it, exit 5.
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    out = tmp_path / "states.png"
    res = run_helicalc_inprocess("states", "--plot", out)
    assert res.returncode == 5
    assert "pip install 'helicalc[plot]'" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not out.exists()


# ----------------------------------------------------------------------------- sweep into descent


def test_sweep_into_descent_runs_and_labels_every_point(run_helicalc):
    res = run_helicalc("sweep", "--vz", "-15:10", "--json")
    assert res.returncode == 0, res.stderr
    rows = json.loads(res.stdout)
    assert len(rows) == 26
    assert all(r["converged"] for r in rows)
    states = [r["flow_state"] for r in rows]
    assert set(states) <= set(descent.FLOW_STATES)
    assert states[-11:] == ["normal thrusting"] * 11  # hover and climb
    assert "vortex ring" in states
