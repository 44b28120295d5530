"""Momentum theory, simple blade element theory and the flow states of axial flight (notes ch. 2, 3, 6).

Commands: ``momentum`` (chapter 2 across climb and descent), ``bet`` (the simple
blade element estimate of chapter 3 beside the combined theory) and ``states``
(the notes' Fig. 9 as a table, optionally a plot with the Castles & Gray
measurements). Exit codes as the rest of the CLI (helicalc/commands/common.py):
0 success, 1 bad input, 2 usage error, 3 the combined theory did not converge
(or, for ``bet --weight-kg``, could not be trimmed to the weight), 5 ``--plot``
without matplotlib installed.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import typer

from helicalc.commands.common import (
    EXIT_NO_EXTRA,
    EXIT_NOT_CONVERGED,
    PLOT_INSTALL_HINT,
    flight_summary,
    handles_input_errors,
    header,
    load,
    warn,
)
from helicalc.commands.options import (
    ALTITUDE,
    COLLECTIVE,
    FLIGHT,
    ISA_OFFSET,
    MEASURED,
    OUTPUT,
    PLOT,
    POWER_W,
    RANGE,
    RATIO,
    ROTOR,
    RPM,
    SOLVER,
    THRUST_N,
    TIP_PITCH,
    LIFT_SLOPE,
    VALUE,
    VZ,
    WEIGHT,
    bad_value,
    check_limits,
    command,
)

theory_app = typer.Typer()

HORSEPOWER_W = 745.69987  # [W] one mechanical horsepower (the notes' design table quotes kg/hp)

MASS = WEIGHT.variant(help="Mass the rotor carries [kg] (thrust = m g).", annotation=float | None, default=None,
                      role=VALUE, settings={})


def _emit(data_json, rows, keys, csv_out, json_out):
    """render.emit with this module's argument order; True when tables should be printed too."""
    from helicalc import render

    return render.emit(data_json, rows, keys, json_out, csv_out)


# ----------------------------------------------------------------------------- momentum


@theory_app.command("momentum")
@handles_input_errors
@command(ROTOR, MASS, THRUST_N, VZ.variant(help="Climb rates [m/s]: a:b[:step] or a value (default: the file's).",
                                          annotation=str | None, role=RANGE),
         POWER_W, FLIGHT, ALTITUDE, ISA_OFFSET, *OUTPUT)
def momentum_command(options):
    """Momentum theory of the notes' chapter 2: v_h, induced velocity and ideal power in climb and descent."""
    import numpy as np

    from helicalc import render
    from helicalc.atmosphere import GRAVITY
    from helicalc.theory import descent, momentum

    weight_kg, thrust_n, power_w = options.weight_kg, options.thrust_n, options.power_w
    json_out, csv_out = options.json_out, options.csv_out
    if (weight_kg is None) == (thrust_n is None):
        raise typer.BadParameter("give one of --weight-kg or --thrust-n", param_hint="momentum")
    options.check("thrust_n", gt=0)
    options.check("power_w", gt=0)
    climb_rates = options.parsed("vz")
    check_limits(weight_kg=weight_kg, climb_rate_m_s=climb_rates)
    case = load(options.rotor, options.flight, **options.overrides())
    thrust = thrust_n if thrust_n is not None else weight_kg * GRAVITY
    density = float(case.air(case.flight.altitude).density)
    area = case.rotor.disc_area
    climb = np.asarray(climb_rates if climb_rates is not None else [case.flight.climb_rate], dtype=float)

    v_h = float(momentum.hover_induced_velocity(thrust, density, area))
    v_i = momentum.axial_induced_velocity(climb, v_h)
    branch = momentum.axial_branch(climb, v_h)
    state = descent.flow_state(climb, thrust, v_h)
    ideal = momentum.axial_ideal_power(thrust, climb, density, area)
    summary = {
        "thrust_n": thrust, "mass_kg": thrust / GRAVITY, "density_kg_m3": density, "disc_area_m2": area,
        "disc_loading_n_m2": float(momentum.disc_loading(thrust, area)),
        "disc_loading_kg_m2": float(momentum.disc_loading(thrust, area)) / GRAVITY,
        "hover_induced_velocity_m_s": v_h, "ideal_hover_power_w": thrust * v_h,
    }
    if power_w is not None:
        summary.update({
            "power_w": power_w,
            "figure_of_merit": float(momentum.figure_of_merit(thrust, power_w, density, area)),
            "power_loading_n_w": float(momentum.power_loading(thrust, power_w)),
            "power_loading_kg_hp": (thrust / GRAVITY) / (power_w / HORSEPOWER_W),
        })
        if summary["figure_of_merit"] > 1:
            warn(f"figure of merit {summary['figure_of_merit']:.4g} > 1: the power given, {power_w:.5g} W, "
                 f"is below the ideal hover power T v_h = {thrust * v_h:.5g} W, which no rotor can reach")
    summary = {key: render._value(value) for key, value in summary.items()}
    rows = []
    for k, v in enumerate(climb):
        rows.append({
            "climb_rate_m_s": float(v), "climb_ratio": float(v / v_h),
            "induced_velocity_m_s": float(v_i[k]), "induced_ratio": float(v_i[k] / v_h),
            "axial_velocity_m_s": float(v + v_i[k]), "ideal_power_w": render._value(ideal[k]),
            "branch": str(branch[k]), "momentum_valid": bool(branch[k] != momentum.EMPIRICAL_BRANCH),
            "flow_state": str(state[k]),
        })
    keys = [c.key for c in render.MOMENTUM_POINTS]
    data = {"rotor": case.rotor.name, "summary": summary, "points": rows}
    if _emit(data, rows, keys, csv_out, json_out):
        title = (f"momentum theory (notes ch. 2): {render.printable(case.rotor.name)}, R = {case.rotor.radius:g} m, "
                 f"altitude {case.flight.altitude:g} m")
        columns = [c for c in render.MOMENTUM_SUMMARY if c.key in summary]
        render.print_quantity_table(title, summary, columns, sys.stdout)
        render.print_row_table(
            "axial flight (\"empirical\": -2 < V_z/v_h < 0, no momentum solution; "
            "empirical curve, docs/descent.md)", rows, render.MOMENTUM_POINTS, sys.stdout)


# ----------------------------------------------------------------------------- bet


def _bemt_hover(case, collective):
    from helicalc.theory.bemt import solve

    return solve(case.rotor, case.conditions(collective=collective, climb_rate=0.0), case.options)


@theory_app.command("bet")
@handles_input_errors
@command(ROTOR, MASS.variant(help="Solve for the pitch that lifts this mass [kg] (hover)."), TIP_PITCH, LIFT_SLOPE,
         FLIGHT, COLLECTIVE, RPM, ALTITUDE, ISA_OFFSET, *SOLVER, *OUTPUT)
def bet_command(options):
    """Simple blade element theory of the notes' chapter 3 in hover, beside the combined theory (BEMT).

    Without --weight-kg: C_T from the tip pitch. With --weight-kg: the tip pitch (and
    collective) for that weight. The simple theory assumes ideal twist theta = theta_t R / r,
    uniform inflow, small angles, no drag, no tip loss and a blade from the hub; the BEMT
    column is the real rotor (its own twist, polar, tip loss, swirl, root cutout).
    """
    from helicalc import render
    from helicalc.atmosphere import GRAVITY
    from helicalc.theory import blade_element as bet

    weight_kg, tip_pitch_deg, lift_slope = options.weight_kg, options.tip_pitch_deg, options.lift_slope
    json_out, csv_out = options.json_out, options.csv_out
    if tip_pitch_deg is not None and weight_kg is not None:
        raise typer.BadParameter("give --tip-pitch or --weight-kg, not both", param_hint="bet")
    check_limits(weight_kg=weight_kg)
    options.check("lift_slope", gt=0)
    options.check("tip_pitch_deg")
    case = load(options.rotor, options.flight, **options.overrides(climb_rate_m_s=0.0))
    r = case.rotor
    air = case.air(case.flight.altitude)
    omega, rho, sound = case.flight.omega, float(air.density), float(air.speed_of_sound)
    tip_speed = omega * r.radius
    area = r.disc_area
    sigma = r.solidity
    a = lift_slope if lift_slope is not None else bet.lift_slope_of(r.polar, 0.75 * tip_speed / sound)
    force = rho * area * tip_speed**2  # C_T -> N
    twist_tip = float(r.pitch_offset_at(1.0))  # theta(R) - theta_75 of the real blade [rad]

    code = 0
    if weight_kg is None:
        theta_t = math.radians(tip_pitch_deg) if tip_pitch_deg is not None else float(bet.tip_pitch_from_collective(case.base_collective()))
        theta_75 = float(bet.collective_from_tip_pitch(theta_t)) if tip_pitch_deg is not None else case.base_collective()
        if not -30.0 <= math.degrees(theta_75) <= 45.0:
            raise bad_value(options.name("tip_pitch_deg"), f"gives a collective theta_75 of {math.degrees(theta_75):.4g} deg, "
                            f"outside -30 to 45 deg (got {tip_pitch_deg!r})")
        ct_s = float(bet.thrust_coefficient(theta_t, sigma, a))
        lam_s = float(bet.inflow_ratio(theta_t, sigma, a))
        sol = _bemt_hover(case, theta_75)
        mode = "thrust from tip pitch"
    else:
        from helicalc.performance.trim import TRIMMED, trim_collective

        ct_s = weight_kg * GRAVITY / force
        theta_t = float(bet.tip_pitch(ct_s, sigma, a))
        lam_s = float(bet.hover_inflow_from_thrust(ct_s))
        trim = trim_collective(r, weight_kg * GRAVITY, 0.0, omega, rho, sound, case.options)
        sol = trim.solution
        theta_75 = float(trim.collective[0])
        if trim.status[0] != TRIMMED:
            render.message(f"warning: the combined theory cannot lift {weight_kg:g} kg here ({trim.status[0]}); "
                           "its column is left blank")
            code = EXIT_NOT_CONVERGED
        mode = "tip pitch for a weight"
    ok = bool(sol.converged[0])
    if not ok and code == 0:
        code = EXIT_NOT_CONVERGED
        render.message("warning: the combined theory did not converge; its column is left blank")
    perf = sol.performance
    bemt = {
        "ct": perf.ct[0], "thrust": perf.thrust[0], "mass": perf.thrust[0] / GRAVITY,
        "collective": math.degrees(theta_75) if ok else None,
        "tip_pitch": math.degrees(theta_75 + twist_tip) if ok else None,
        "inflow": perf.mean_induced_velocity[0] / tip_speed, "power": perf.power[0],
        "fm": perf.figure_of_merit[0],
    }
    ideal_power = ct_s * force * lam_s * tip_speed  # T V_i: the simple theory has no profile power
    simple = {
        "ct": ct_s, "thrust": ct_s * force, "mass": ct_s * force / GRAVITY,
        "collective": math.degrees(float(bet.collective_from_tip_pitch(theta_t))),
        "tip_pitch": math.degrees(theta_t), "inflow": lam_s, "power": ideal_power, "fm": 1.0,
    }
    labels = [
        ("ct", "C_T", "-"), ("thrust", "thrust", "N"), ("mass", "mass lifted (thrust / g)", "kg"),
        ("collective", "collective theta_75", "deg"), ("tip_pitch", "tip pitch theta_t", "deg"),
        ("inflow", "inflow ratio (simple: phi_t; BEMT: mean V_i / Omega R)", "-"),
        ("power", "power (simple: induced T V_i only)", "W"), ("fm", "figure of merit", "-"),
    ]
    rows = []
    for key, label, unit in labels:
        s_val = render._value(simple[key])
        b_val = render._value(bemt[key]) if ok else None
        diff = None
        if s_val is not None and b_val is not None and s_val != 0:
            diff = 100.0 * (b_val / s_val - 1.0)
        rows.append({"quantity": label, "unit": unit, "simple_bet": s_val, "bemt": b_val, "difference_pct": diff})
    inputs = {"solidity": sigma, "lift_slope_per_rad": a, "tip_speed_m_s": tip_speed, "density_kg_m3": rho,
              "weight_kg": weight_kg, "mode": mode}
    from helicalc.api.axial import described

    how = {k: (v[0] if isinstance(v, list) else v) for k, v in described(case, rho, omega, 0.0, sound).items()}
    data = {"rotor": r.name, "inputs": inputs, "bemt_computed_with": how, "rows": rows}
    if _emit(data, rows, [c.key for c in render.BET], csv_out, json_out):
        title = (f"simple blade element theory vs combined theory, hover, {mode}: {header(case)}\n"
                 f"{flight_summary(case, 0.0)}\nsigma = {sigma:.4g}, lift slope a = {a:.4g} /rad "
                 f"(simple theory: ideal twist, uniform inflow, no drag, no tip loss, blade from the hub)")
        render.print_row_table(title, rows, render.BET, sys.stdout)
    if code:
        raise typer.Exit(code)


# ----------------------------------------------------------------------------- states


def _states_rows(ratios, v_h):
    import numpy as np

    from helicalc.theory import descent, momentum

    x = np.asarray(ratios, dtype=float)
    e = momentum.axial_induced_velocity(x, 1.0)
    branch = momentum.axial_branch(x, 1.0)
    state = descent.state_of_ratio(x)
    rows = []
    for k in range(x.size):
        dims = v_h is not None and math.isfinite(v_h)
        rows.append({
            "climb_ratio": float(x[k]), "induced_ratio": float(e[k]), "axial_ratio": float(x[k] + e[k]),
            "climb_rate_m_s": float(x[k] * v_h) if dims else None,
            "induced_velocity_m_s": float(e[k] * v_h) if dims else None,
            "branch": str(branch[k]), "momentum_valid": bool(branch[k] != momentum.EMPIRICAL_BRANCH),
            "flow_state": str(state[k]),
        })
    return rows


def castles_gray_rows():
    """The Castles & Gray run-4 points beside helicalc's curve, the published fit (kappa 1.15)
    and momentum theory's normal-working-state relation (their eq. 15), as rows."""
    import numpy as np

    from helicalc import render
    from helicalc.theory import descent, momentum
    from helicalc.validation.loader import castles_gray_run4

    data = castles_gray_run4()
    lam2 = data["descent_ratio"]
    x = -lam2
    curve = momentum.axial_induced_velocity(x, 1.0)
    fit = np.where((x >= -2) & (x <= 0), descent.leishman_fit(x), np.nan)
    normal = lam2 / 2 + np.sqrt(lam2**2 / 4 + 1)  # Castles & Gray eq. 15, descent positive
    windmill = momentum.windmill_brake_induced_velocity(x, 1.0)
    mom = np.where(lam2 >= 2, windmill, normal)
    rows = []
    for k in range(lam2.size):
        rows.append({
            "descent_ratio": float(lam2[k]),
            "measured_thrust": render._value(data["induced_ratio_thrust"][k]),
            "measured_torque": render._value(data["induced_ratio_torque"][k]),
            "curve": float(curve[k]), "published_fit": render._value(fit[k]), "momentum": float(mom[k]),
            "difference": render._value(data["induced_ratio_thrust"][k] - curve[k]),
            "flow_state": str(descent.state_of_ratio(x[k])),
        })
    return rows


@theory_app.command("states")
@handles_input_errors
@command(ROTOR, RATIO, MASS.variant(help="Mass [kg] for v_h (default: the BEMT hover thrust at the file's "
                                         "condition)."),
         MEASURED, PLOT, FLIGHT, COLLECTIVE, RPM, ALTITUDE, ISA_OFFSET, *OUTPUT)
def states_command(options):
    """Flow states of axial flight, the notes' Fig. 9: V_i / v_h against V_z / v_h, with the measurements."""
    from helicalc import render
    from helicalc.atmosphere import GRAVITY
    from helicalc.theory import momentum

    weight_kg, measured, plot = options.weight_kg, options.measured, options.plot
    json_out, csv_out = options.json_out, options.csv_out
    check_limits(weight_kg=weight_kg)
    values = options.parsed("ratios")
    if plot is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            render.message(f"error: {PLOT_INSTALL_HINT}")
            raise typer.Exit(EXIT_NO_EXTRA) from None
    case = load(options.rotor, options.flight, **options.overrides(climb_rate_m_s=0.0))
    density = float(case.air(case.flight.altitude).density)
    if weight_kg is not None:
        thrust = weight_kg * GRAVITY
    else:
        thrust = float(_bemt_hover(case, case.base_collective()).performance.thrust[0])
    v_h = float(momentum.hover_induced_velocity(thrust, density, case.rotor.disc_area)) if thrust > 0 else float("nan")
    rows = _states_rows(values, v_h)
    compare = castles_gray_rows()
    if measured:
        out_rows, columns = compare, render.CASTLES_GRAY
        data = {"source": "Castles & Gray, NACA TN-2474 (1951), Table I, run 4", "points": compare}
    else:
        out_rows, columns = rows, render.STATES
        data = {"rotor": case.rotor.name, "thrust_n": render._value(thrust),
                "hover_induced_velocity_m_s": render._value(v_h), "points": rows}
    if _emit(data, out_rows, [c.key for c in columns], csv_out, json_out):
        if measured:
            title = ("Castles & Gray (NACA TN-2474, 1951) run 4, C_T = 0.004: measured V_i/v_h against "
                     "helicalc's empirical curve (kappa = 1), the published fit (kappa = 1.15) and momentum theory")
        else:
            title = (f"flow states of axial flight (notes Fig. 9): {render.printable(case.rotor.name)}, thrust {thrust:.5g} N, "
                     f"v_h = {v_h:.4g} m/s")
        render.print_row_table(title, out_rows, columns, sys.stdout)
    if plot is not None:
        from helicalc import plotting

        written = plotting.flow_states_figure(rows, compare, plot,
                                              title=f"{case.rotor.name}: flow states of axial flight")
        render.message(f"plot written to {written}")
