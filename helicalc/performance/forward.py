"""The helicopter in level or climbing forward flight: the power curve.

At each speed V (and climb rate V_c) the main rotor is trimmed propulsively
(helicalc.theory.forward.trim_propulsive: its force balances the weight and the
fuselage drag D = rho V^2 f / 2, with zero first-harmonic flapping relative to
the shaft); the tail rotor, edgewise in the same free stream (its advance ratio
V / (Omega_TR R_TR), no shaft tilt, a rigid blade, uniform inflow), is trimmed to
the anti-torque thrust Q_MR / l_TR; the power budget is that of the hover trim
(helicalc.performance.power). At V = 0 the main rotor's propulsive trim is the
hover trim of the same inflow model.

The speed limits of the curve:
- power: the power required meets the power available (the engine at this
  density), found by linear interpolation of the margin between speeds;
- retreating-blade stall: an element on the retreating side (outside reversed
  flow, x >= 0.5) is past its section's stall incidence at its Mach number
  (the onset the lecture notes' ch. 1 (g) describe, near psi = 270-300 deg at
  the tip);
- advancing-tip Mach number: (1 + mu) Omega R / a above the helicopter's
  max_advancing_tip_mach (default 0.9: the advancing tips of production
  rotors reach about 0.85-0.9 at their never-exceed speed, where the drag
  divergence and noise set in; Leishman 2006, sec. 1.x and 5.x);
- trim: the propulsive trim has no solution (reported with what was last seen).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from helicalc.methods import trim_propulsive, trim_wind_tunnel
from helicalc.theory.forward import BladeFlap, ForwardConditions, ForwardOptions
from helicalc.theory.forward.solve import in_blocks

from .power import PowerBudget, power_budget
from .tail import anti_torque_thrust

LIMIT_POWER = "power available"
LIMIT_STALL = "retreating-blade stall"
LIMIT_MACH = "advancing-tip Mach number"
LIMIT_TRIM = "no trim"
LIMIT_NONE = "none within the speeds computed"


@dataclass(frozen=True)
class PowerCurve:
    """main: the main rotor's ForwardSolution; tail: the tail rotor's (None without one);
    power: PowerBudget [W]; parasite_power D V [W] and climb_power W V_c [W] per point;
    trimmed: main (and tail) rotor trimmed."""

    main: object
    tail: object | None
    power: PowerBudget
    parasite_power: np.ndarray
    climb_power: np.ndarray
    trimmed: np.ndarray


def power_curve(rotor, cond: ForwardConditions, weight, drag_area, options: ForwardOptions, flap: BladeFlap,
                tail=None, engine=None, progress=None) -> PowerCurve:
    """Trim the helicopter at every point of cond: weight W [N], drag_area f [m^2]; tail: the
    TailRotor (or None), engine: the Engine (or None); progress(done, total) after each
    block of main-rotor trims (helicalc.theory.forward.solve.in_blocks)."""
    main = in_blocks(trim_propulsive, cond,
                     {"weight": weight, "drag_area": drag_area}, progress, rotor=rotor, options=options, flap=flap)
    tail_solution, tail_power = None, None
    trimmed = main.converged.copy()
    if tail is not None:
        omega_tr = tail.speed(cond.omega)
        tail_cond = ForwardConditions.broadcast(cond.speed, 0.0, 0.0, omega_tr, cond.density, cond.speed_of_sound)
        tail_options = ForwardOptions(azimuths=options.azimuths, inflow="uniform", flapping="none",
                                      bemt=options.bemt)
        thrust = np.where(main.converged, anti_torque_thrust(main.torque, tail.arm), 1.0)
        tail_solution = trim_wind_tunnel(tail.rotor, tail_cond, thrust, 0.0, 0.0, tail_options,
                                         BladeFlap.of(tail.rotor))
        tail_power = np.where(main.converged, tail_solution.power, np.nan)
        trimmed &= tail_solution.converged
    budget = power_budget(main.power, tail_power, engine, cond.density)
    speed = np.hypot(cond.speed, cond.climb_rate)
    parasite = 0.5 * cond.density * speed**3 * np.asarray(drag_area, dtype=float)
    return PowerCurve(main=main, tail=tail_solution, power=budget, parasite_power=parasite,
                      climb_power=np.asarray(weight, dtype=float) * cond.climb_rate, trimmed=trimmed)


def _vertex(x, y, i):
    """The vertex (x, y) of the parabola through points i-1, i, i+1 (the point itself at an end)."""
    if i <= 0 or i >= len(x) - 1:
        return float(x[i]), float(y[i])
    x0, x1, x2 = x[i - 1:i + 2]
    y0, y1, y2 = y[i - 1:i + 2]
    denom = (x0 - x1) * (x0 - x2) * (x1 - x2)
    a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denom
    b = (x2**2 * (y0 - y1) + x1**2 * (y2 - y0) + x0**2 * (y1 - y2)) / denom
    if not a > 0:
        return float(x[i]), float(y[i])
    xv = -b / (2 * a)
    return float(xv), float(np.polyval([a, b, (y0 - a * x0**2 - b * x0)], xv))


def summary(speed, power_required, power_available, stalled, tip_mach, max_tip_mach, trimmed) -> dict:
    """The curve's characteristic speeds [m/s]: min_power_speed_m_s (the parabola through the
    lowest point and its neighbours: best endurance and best rate of climb) with
    min_power_w; best_range_speed_m_s, the largest V / P (the tangent from the origin, the
    same refinement of V / P); max_speed_m_s and max_speed_limit: the first speed at which
    a limit of the module docstring is reached (power by interpolation of the margin;
    the others at the first speed computed past them), and the limits seen anywhere."""
    speed = np.asarray(speed, dtype=float)
    order = np.argsort(speed)
    v, p, pav = speed[order], np.asarray(power_required)[order], np.asarray(power_available)[order]
    ok = np.asarray(trimmed)[order]
    stalled, mach = np.asarray(stalled)[order], np.asarray(tip_mach)[order]
    out = {"min_power_speed_m_s": None, "min_power_w": None, "best_range_speed_m_s": None,
           "max_speed_m_s": None, "max_speed_limit": LIMIT_NONE}
    valid = ok & np.isfinite(p)
    if valid.any():
        vv, pv = v[valid], p[valid]
        i = int(np.argmin(pv))
        out["min_power_speed_m_s"], out["min_power_w"] = _vertex(vv, pv, i)
        moving = vv > 0
        if moving.any():
            ratio = np.where(moving, vv / pv, -np.inf)
            j = int(np.argmax(ratio))
            xv, _ = _vertex(vv, -ratio, j)  # the largest V/P: the vertex of -V/P
            out["best_range_speed_m_s"] = xv
    # the first limit in speed order
    for k in range(v.size):
        if not ok[k]:
            out["max_speed_m_s"], out["max_speed_limit"] = float(v[k]), LIMIT_TRIM
            break
        if np.isfinite(pav[k]) and p[k] > pav[k]:
            if k > 0 and ok[k - 1] and np.isfinite(p[k - 1]):
                m0, m1 = pav[k - 1] - p[k - 1], pav[k] - p[k]
                vmax = v[k - 1] + (v[k] - v[k - 1]) * m0 / (m0 - m1)
            else:
                vmax = v[k]
            out["max_speed_m_s"], out["max_speed_limit"] = float(vmax), LIMIT_POWER
            break
        if stalled[k]:
            out["max_speed_m_s"], out["max_speed_limit"] = float(v[k]), LIMIT_STALL
            break
        if mach[k] > max_tip_mach:
            out["max_speed_m_s"], out["max_speed_limit"] = float(v[k]), LIMIT_MACH
            break
    return out
