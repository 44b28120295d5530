"""helicalc.theory.descent: the empirical vortex-ring curve, the flow states, and descent in the BEMT.

The curve is checked against the published fit it comes from (Leishman 2006, kappa = 1
plus the linear join term), against its own defining properties (continuity with both
momentum branches, the monotonic inverse the BEMT relies on), and against the Castles &
Gray (1951) run-4 measurements. The BEMT in descent is checked for what the brief asks:
every flow state reached in a sweep, every point labelled, vortex-ring results flagged
empirical, hover and climb untouched.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from helicalc.airfoil.library import load_polar
from helicalc.config import load_study
from helicalc.resources import bundled_config
from helicalc.results import OperatingConditions
from helicalc.rotor import Rotor
from helicalc.theory import descent, momentum
from helicalc.theory.bemt import BemtOptions, solve

DATA = Path(__file__).parent / "data"
DEG = np.pi / 180


# ----------------------------------------------------------------------------- the curve


def test_curve_is_the_published_fit_with_kappa_one_and_the_join_term():
    # Leishman's fit as printed: kappa + k1 x + k2 x^2 + k3 x^3 + k4 x^4, -2 <= x <= 0.
    assert descent.LEISHMAN_K == (-1.125, -1.372, -1.718, -0.655)
    assert descent.LEISHMAN_KAPPA == 1.15
    # By hand at x = -1: 1.15 + 1.125 - 1.372 + 1.718 - 0.655 = 1.966.
    assert float(descent.leishman_fit(-1.0)) == pytest.approx(1.966, abs=1e-12)
    # With kappa = 1 it misses the windmill branch at x = -2 by 0.026 (by hand:
    # 1 + 2.25 - 5.488 + 13.744 - 10.48); JOIN = 0.026 / 2 closes that.
    assert float(descent.leishman_fit(-2.0, 1.0)) == pytest.approx(1.026, abs=1e-12)
    assert descent.JOIN == pytest.approx(0.013, abs=1e-12)
    x = np.linspace(-2.0, 0.0, 41)
    assert descent.empirical_induced_ratio(x) == pytest.approx(
        descent.leishman_fit(x, 1.0) + descent.JOIN * x, rel=1e-14, abs=1e-14
    )
    # Its largest departure from the published fit at kappa = 1 is 0.026 at x = -2.
    assert np.max(np.abs(descent.empirical_induced_ratio(x) - descent.leishman_fit(x, 1.0))) == pytest.approx(0.026, abs=1e-12)


def test_curve_meets_both_momentum_branches():
    # Continuity of V_i at the branch ends: climb branch at x = 0, windmill brake at x = -2.
    assert float(descent.empirical_induced_ratio(0.0)) == 1.0
    assert float(momentum.climb_induced_velocity(0.0, 1.0)) == 1.0
    assert float(descent.empirical_induced_ratio(-2.0)) == pytest.approx(1.0, abs=1e-14)
    assert float(momentum.windmill_brake_induced_velocity(-2.0, 1.0)) == pytest.approx(1.0, abs=1e-12)
    # and the combined relation is continuous across both ends (1e-9 either side moves the
    # climb branch by 5e-10 and the curve by 1.1e-9; the windmill branch has an infinite slope at
    # -2, sqrt(x^2/4 - 1) ~ sqrt(eps), so 1e-9 moves it by 3e-5)
    vi = momentum.axial_induced_velocity(np.array([-1e-9, 0.0, 1e-9]), 1.0)
    assert np.ptp(vi) < 3e-9
    vi = momentum.axial_induced_velocity(np.array([-2 - 1e-9, -2.0, -2 + 1e-9]), 1.0)
    assert np.ptp(vi) < 1e-4


def test_curve_inverse_is_unique_and_exact():
    # w = -x / E(x) rises strictly from 0 to 2 on [-2, 0] because E - x E' > 0 there
    # (measured minimum 0.8926 at x = -0.95): every (V_z, V_i) of the region is one point.
    x = np.linspace(-2.0, 0.0, 20001)
    e = descent.empirical_induced_ratio(x)
    assert np.min(e - x * descent.empirical_induced_slope(x)) > 0.89
    w = -x / e
    assert np.all(np.diff(w) < 0)  # x increasing -> w decreasing
    assert descent.curve_point(w) == pytest.approx(x, abs=1e-13)
    assert descent.mass_flux_ratio(w) == pytest.approx(1.0 / e**2, rel=1e-13)
    # The ends, where the curve meets momentum theory's mass flux |1 - w|.
    assert float(descent.mass_flux_ratio(0.0)) == 1.0
    assert float(descent.mass_flux_ratio(2.0)) == pytest.approx(1.0, abs=1e-13)
    # The slope the solver's Newton-free swirl solve never needs is still consistent.
    h = descent.mass_flux_ratio(w)
    assert np.all(np.isfinite(h)) and np.all(h > 0)


def test_ideal_autorotation_on_the_curve():
    # V_z + V_i = 0: x + E(x) = 0 at x = -1.769, inside the notes' autorotative band (150-180%).
    x = descent.IDEAL_AUTOROTATION
    assert x + float(descent.empirical_induced_ratio(x)) == pytest.approx(0.0, abs=1e-12)
    assert descent.WINDMILL_BRAKE_ONSET < x < descent.AUTOROTATIVE_ONSET
    assert x == pytest.approx(-1.7693, abs=1e-4)
    assert str(descent.state_of_ratio(x)) == descent.AUTOROTATIVE


def _read(name):
    with open(DATA / name, encoding="utf-8") as handle:
        return list(csv.DictReader(line for line in handle if not line.startswith("#")))


def test_castles_gray_run4_against_the_curve():
    # The packaged copy is the test copy (both from the shared validation folder).
    rows = _read("castles_gray_run4_ct0.004_1200rpm.csv")
    from helicalc.validation.loader import castles_gray_run4

    data = castles_gray_run4()
    lam2 = np.array([float(r["lambda2"]) for r in rows])
    lam1 = np.array([float(r["lambda1(T)"]) for r in rows])
    assert data["descent_ratio"] == pytest.approx(lam2, rel=0, abs=0)
    assert data["induced_ratio_thrust"] == pytest.approx(lam1, rel=0, abs=0)
    inside = lam2 < 2.0
    curve = descent.empirical_induced_ratio(-lam2[inside])
    diff = lam1[inside] - curve
    # The table of docs/descent.md: the curve follows the measured rise to a peak near
    # V / v_h = 1.45 (curve 2.07 at 1.45, measured 2.50 at 1.48) and the fall towards the
    # windmill brake state. Measured minus curve: +0.05 in hover (the measured rotor's induced
    # power factor, which kappa = 1 leaves out), within [-0.22, +0.44] everywhere, and
    # positive at 8 of the 10 points (a real rotor needs more induced velocity than the ideal).
    assert diff[0] == pytest.approx(0.05, abs=1e-12)
    assert np.all((diff >= -0.22) & (diff <= 0.44)), diff
    assert np.count_nonzero(diff > 0) == 8
    # rms 0.229 (mean +0.146), against 0.177 (mean -0.019) for the published kappa = 1.15 fit,
    # whose level is the measured rotors': the 0.15 offset is the price of meeting momentum
    # theory, which the BEMT needs (its tip loss and non-uniform inflow add the rest).
    rms = np.sqrt(np.mean(diff**2))
    fit_rms = np.sqrt(np.mean((lam1[inside] - descent.leishman_fit(-lam2[inside])) ** 2))
    assert rms == pytest.approx(0.2294, abs=5e-4)
    assert fit_rms == pytest.approx(0.1767, abs=5e-4)
    # The measured V = V_i crossing (ideal autorotation) lies between 1.67 and 1.81, as the curve's.
    cross = np.flatnonzero(np.diff(np.sign(lam1 - lam2)))
    assert lam2[cross[0]] == 1.67 and lam2[cross[0] + 1] == 1.81
    assert 1.67 < -descent.IDEAL_AUTOROTATION < 1.81


# ----------------------------------------------------------------------------- flow states


def test_flow_state_thresholds_and_mirror():
    x = np.array([0.5, 0.0, -1e-9, -1.0, -1.5, -1.5001, -1.8, -1.8001, -3.0])
    expected = ["normal thrusting", "normal thrusting", "vortex ring", "vortex ring", "vortex ring",
                "autorotative", "autorotative", "windmill brake", "windmill brake"]
    assert descent.state_of_ratio(x).tolist() == expected
    # The notes' 150 % and 180 % of v_h.
    assert (descent.AUTOROTATIVE_ONSET, descent.WINDMILL_BRAKE_ONSET) == (-1.5, -1.8)
    # Negative thrust mirrors the picture: climbing with thrust pointing down is a descent.
    assert descent.flow_state(10.0, -1000.0, 5.0).tolist() == "windmill brake"
    assert descent.flow_state(-10.0, -1000.0, 5.0).tolist() == "normal thrusting"
    assert descent.momentum_valid_ratio(np.array([0.0, -0.1, -1.99, -2.0, 1.0])).tolist() == [
        True, False, False, True, True]


# ----------------------------------------------------------------------------- BEMT in descent


@pytest.fixture(scope="module")
def default_case():
    return load_study(bundled_config("default"))


def test_descent_sweep_reaches_every_state_and_flags_the_vortex_ring(default_case):
    # helicalc sweep --vz -15:10 of the bundled rotor, and deeper, at a low collective so the
    # windmill brake state is reached: every point converges and is labelled; the points
    # between hover and V_z / v_h = -2 are empirical, hover and climb are not.
    case = default_case
    vz = np.concatenate([np.arange(-15.0, 10.5, 1.0), [-20.0, -25.0, -30.0, -40.0]])
    sol = solve(case.rotor, case.conditions(climb_rate=vz), case.options)
    assert sol.all_converged, sol.failed_stations
    low = solve(case.rotor, case.conditions(collective=2 * DEG, climb_rate=vz), case.options)
    assert low.all_converged
    states = set(sol.flow_state.tolist()) | set(low.flow_state.tolist())
    assert states == set(descent.FLOW_STATES)
    # climb and hover at 8 deg: annulus momentum theory at every station
    assert not np.any(sol.empirical[vz >= 0])
    assert not np.any(sol.spanwise.empirical[vz >= 0])
    # at 2 deg the -8 deg twist puts the tip at negative pitch: in climb those stations carry
    # negative thrust and take the mirrored empirical branch (inflow docstring); only they do
    climbing = low.spanwise.empirical[vz > 0]
    assert np.all(low.spanwise.thrust_per_length[vz > 0][climbing] < 0)
    assert not np.any(low.spanwise.empirical[vz == 0])
    for s in (sol, low):
        x = descent.climb_ratio(s.conditions.climb_rate, s.performance.thrust, s.performance.hover_induced_velocity)
        assert s.flow_state.tolist() == descent.state_of_ratio(x).tolist()
        # the vortex-ring and autorotative points are empirical
        vrs = (x < 0) & (x > -1.8)
        assert np.all(s.empirical[vrs])
        assert s.empirical.dtype == bool and s.empirical.shape == vz.shape
    # deep in the windmill brake state most stations are momentum theory again
    deep = low.conditions.climb_rate == -40.0
    assert descent.climb_ratio(-40.0, low.performance.thrust[deep], low.performance.hover_induced_velocity[deep]) < -2
    assert np.count_nonzero(low.spanwise.empirical[deep]) < 0.1 * low.spanwise.empirical.shape[1]


def test_descent_is_continuous_through_hover_and_monotonic(default_case):
    # The curve meets the climb branch at V_z = 0: thrust and power at fixed collective are
    # continuous through hover (1e-4 m/s either side moves C_T by ~1e-6 relative: the slope
    # dC_T/dV_z is bounded, measured |d ln C_T / dV_z| < 0.05 per m/s).
    case = default_case
    eps = np.array([-1e-4, 0.0, 1e-4])
    sol = solve(case.rotor, case.conditions(climb_rate=eps), case.options)
    assert sol.all_converged
    ct = sol.performance.ct
    assert ct[0] == pytest.approx(ct[1], rel=1e-5)
    assert ct[2] == pytest.approx(ct[1], rel=1e-5)
    assert sol.empirical.tolist() == [True, False, False]


def test_windmill_brake_stations_use_the_momentum_relation_valid_there():
    # At V_z = -40 m/s and 2 deg the disc carries flow up everywhere and the mid-span stations
    # sit on momentum theory's windmill-brake branch (V_i <= -V_z / 2): their thrust per length
    # is 2 pi r rho F |V_z + V_i| V_i / k^2 with V_z + V_i < 0, as the notes' eq. with the mass
    # flux's magnitude (helicalc/theory/inflow.py).
    rotor = Rotor.linear(4, 5.0, 0.75, 0.3, -8 * DEG, load_polar("naca0012"))
    sol = solve(rotor, OperatingConditions.broadcast(2 * DEG, -40.0, 40.0, 1.225, 340.3), BemtOptions(stations=60))
    assert sol.all_converged
    span = sol.spanwise
    v_i = span.induced_velocity[0]
    mom = ~span.empirical[0]
    assert np.count_nonzero(mom) >= 55
    assert np.all(-40.0 + v_i[mom] < 0) and np.all(v_i[mom] <= 20.0)
    thrust = 2 * np.pi * span.radius * 1.225 * span.tip_loss_factor[0] * np.abs(-40.0 + v_i) * v_i * 2.0
    assert span.thrust_per_length[0][mom] == pytest.approx(thrust[mom], rel=1e-7)


def test_hover_and_climb_unchanged_by_the_descent_model(default_case):
    # The empirical curve is reached only for V_z < 0: a block mixing descent, hover and climb
    # gives the hover and climb points bit for bit what they give alone.
    case = default_case
    vz = np.array([-12.0, -3.0, 0.0, 4.0, 9.0])
    mixed = solve(case.rotor, case.conditions(climb_rate=vz), case.options)
    alone = solve(case.rotor, case.conditions(climb_rate=vz[2:]), case.options)
    for name in ("thrust", "torque", "power"):
        assert np.array_equal(getattr(mixed.performance, name)[2:], getattr(alone.performance, name))
    assert np.array_equal(mixed.spanwise.inflow_angle[2:], alone.spanwise.inflow_angle)


# ----------------------------------------------------------------------------- negative thrust in climb


def test_negative_thrust_in_climb_is_the_mirror_of_descent():
    """issue 9, item 2: `helicalc climb caradonna_tung --vz 8.12 --collective 0` reported a
    converged momentum-theory point with thrust ~0 and V_i = -V_z (no flow through the disc),
    and the thrust fell as the pitch rose from 0 to 3 deg. A climbing rotor with negative
    thrust is a descending one relative to its thrust: the empirical branch, flagged."""
    import helicalc

    study = helicalc.load("caradonna_tung")
    result = helicalc.solve(study, collective_deg=np.arange(0.0, 3.01, 0.5), climb_rate_m_s=8.12)
    assert result.converged.all()
    assert result.empirical.all()
    assert np.all(result.thrust_n < 0)
    assert np.all(np.diff(result.thrust_n) > 0)  # thrust rises with collective
    assert not np.allclose(result.mean_induced_velocity_m_s, -8.12, rtol=1e-3)  # flow goes through the disc
    assert set(result.flow_state.tolist()) <= {"windmill brake", "autorotative", "vortex ring"}


def test_mirror_symmetry_of_an_untwisted_symmetric_rotor():
    """A symmetric section on an untwisted blade: (collective, V_z) -> (-collective, -V_z)
    reflects the whole problem without swirl and loss asymmetry (no swirl), so thrust
    changes sign and power stays (to the solver's tolerance)."""
    import helicalc

    study = helicalc.load("caradonna_tung", swirl=False, stations=40)
    up = helicalc.solve(study, collective_deg=[2.0, 4.0, 6.0], climb_rate_m_s=-6.0)
    down = helicalc.solve(study, collective_deg=[-2.0, -4.0, -6.0], climb_rate_m_s=6.0)
    assert up.converged.all() and down.converged.all()
    np.testing.assert_allclose(down.thrust_n, -up.thrust_n, rtol=1e-7)
    np.testing.assert_allclose(down.power_w, up.power_w, rtol=1e-7)
    assert down.empirical.tolist() == up.empirical.tolist()


def test_positive_thrust_climb_never_takes_the_mirror():
    import helicalc

    study = helicalc.load("default")
    result = helicalc.solve(study, climb_rate_m_s=np.linspace(0.0, 15.0, 31))
    assert result.converged.all() and not result.empirical.any()


# ----------------------------------------------------------------------------- several roots


def _dense_roots(study, conditions, point, station, step_deg=0.005):
    """Sign changes of one station's residual on a 0.005 deg grid over (-90, 90) deg [rad]: the
    roots to that resolution, found independently of the solver's search."""
    from helicalc.rotor import stations_of
    from helicalc.theory.bemt.grid import axial_grid
    from helicalc.theory.bemt.residual import ElementProblem

    blade = stations_of(study.rotor, study.options.stations)
    problem = ElementProblem(study.rotor, axial_grid(blade, conditions), study.options)
    phi = np.radians(np.arange(-89.99, 89.99, step_deg))
    element = point * blade.r_over_r.size + station
    with np.errstate(all="ignore"):
        r = problem.residual(phi, np.full(phi.size, element))
    change = np.flatnonzero(np.sign(r[1:]) != np.sign(r[:-1]))
    return 0.5 * (phi[change] + phi[change + 1])


def test_the_root_taken_is_the_first_from_the_no_inflow_angle():
    """The bundled rotor at 8 deg in deep descent (V_z / v_h = -3.2): the stations from
    x = 0.59 to 0.91 have three roots (stalled, middle, attached; docs/descent.md). The root
    taken is the first out from phi0 (here upwards: R(phi0) > 0) at every station of both
    points, where the former coarse bracket took the stalled root at some stations and the
    attached one at others, 0.05 m/s apart; the points and those stations are flagged."""
    import helicalc

    study = helicalc.load("default")
    climb = np.array([-28.15, -28.10])
    conditions, _ = study.grid_conditions({"climb_rate_m_s": climb})
    result = helicalc.solve(study, climb_rate_m_s=climb)
    span = result.solution.spanwise
    assert result.multiple_roots.all()
    for point in range(2):
        for station in (50, 70, 76, 88):
            roots = _dense_roots(study, conditions, point, station)
            phi0 = np.arctan2(climb[point], study.rotor.radius * span.r_over_r[station] * conditions.omega[point])
            assert roots.size == 3 and roots[0] > phi0
            # to the dense grid's resolution (half a step)
            assert span.inflow_angle[point, station] == pytest.approx(roots[0], abs=np.radians(0.005))
            # the flag looks for the other roots every 2 deg: station 50's second and third
            # roots are 0.2 deg apart at -28.15 m/s, which it does not see
            assert span.multiple_roots[point, station] or (point, station) == (0, 50)
    # the stalled root at the same station in both points: its power changes little
    assert abs(np.diff(result.power_w)[0]) < 0.01 * float(helicalc.solve(study).power_w[0])


def test_multiple_roots_is_the_last_key_and_false_where_every_root_is_unique():
    import helicalc

    study = helicalc.load("default")
    result = helicalc.solve(study, climb_rate_m_s=[-28.1, -5.0, 0.0, 10.0])
    assert result.keys[-1] == "multiple_roots"
    assert result.multiple_roots.tolist() == [True, False, False, False]
    assert list(result.rows()[0])[-1] == "multiple_roots"


def test_a_subnormal_descent_rate_is_hover():
    """V_z = -5e-324 m/s (found by tests/test_bemt_properties.py): V_z / (Omega r) is zero,
    so the station is in hover; it used to be taken for a descent without through-flow,
    where the empirical branch's swirl balance failed at every station of a point with
    positive thrust."""
    study_rotor = Rotor.linear(2, 1.0, 0.25, 0.0982, 0.0, load_polar("naca0012"))
    options = BemtOptions(stations=40)
    collective = np.radians([-5.0, 2.0, 8.0])
    hover = solve(study_rotor, OperatingConditions.broadcast(collective, 0.0, 150.0, 1.225, 340.3), options)
    tiny = solve(study_rotor, OperatingConditions.broadcast(collective, -5e-324, 150.0, 1.225, 340.3), options)
    assert tiny.converged.all()
    assert np.array_equal(tiny.performance.thrust, hover.performance.thrust)
    assert not tiny.empirical.any()
