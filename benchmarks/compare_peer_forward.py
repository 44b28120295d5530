"""Code-to-code check in forward flight: helicalc against the peer code dynbem 0.8.0 (PyPI).

The peer is a benchmark-only dependency, never a runtime one. Run it in its own environment:

    python3 -m venv /tmp/peerfw
    /tmp/peerfw/bin/pip install dynbem==0.8.0 -e .
    /tmp/peerfw/bin/python benchmarks/compare_peer_forward.py      # Markdown tables to stdout, ~7 s
    /tmp/peerfw/bin/python benchmarks/compare_peer_forward.py --smoke   # three points: that it runs

Same rotor and section in both codes: the Caradonna-Tung-like rotor of compare_peer.py (2 blades,
R 1.143 m, sigma 0.106, untwisted), 8 deg collective, no cyclic, C_L = 6.07 alpha clipped at 1.2,
C_D = 0.0081, no compressibility, sea level, 100 stations x 36 azimuths, rigid blades that do not
flap (helicalc flapping="none"; dynbem flaps only when its RotorDefinition has a `flap:` section,
and even then only as a correction of the hub loads after the sweep), shaft angles -5, 0, +5 deg,
mu 0 to 0.35. helicalc is run with each of its inflow models (uniform, linear, annulus).

dynbem's frames and signs (its docs/BEM_COMMON.md sections 1-8 and 14, its API.md, and the
experiments of table 1):

- World axes NED (x north, y east, z down). R_hub maps hub to world; the hub z axis R_hub[:, 2]
  runs down the shaft and the thrust acts along -z_hub (F_world[2] < 0 for lift in hover); the
  hub x axis R_hub[:, 0] is the nose, where dynbem's azimuth is zero.
- Forward speed: v_hub_world = (V, 0, 0) flies north in still air; only v_rel = wind_world -
  v_hub_world matters (wind_world = (-V, 0, 0) gives identical loads; API.md's example calls
  wind_world = (10, 0, 0) a headwind, but with R_hub = I that air comes from the tail).
- Shaft tilt: R_hub = R_y(-alpha_s) (a nose-down pitch by alpha_s), hub axis
  (-sin alpha_s, 0, cos alpha_s); then dynbem's v_climb = v_rel . z_hub = V sin(alpha_s) is
  helicalc's lambda_c Omega R (positive: flow down through the disc) and its
  mu = |v_rel in plane| / (Omega R) = V cos(alpha_s) / (Omega R). A forward tilt gives a
  forward force: world F_x = +71 N at alpha_s = +5 deg, mu 0.2, and -141 N at -5 deg.
- Rotation counter-clockwise seen from above; azimuth from the nose in the sense of rotation,
  blade direction (cos psi, -sin psi, 0), so psi_dynbem = 90 deg is west and
  psi_helicalc = psi_dynbem + 180 deg (same sense, tail instead of nose). The element sees
  v_t = Omega r + v_x,hub sin(psi) + v_y,hub cos(psi): in flight north the advancing blade is on
  the east (+y) side. Confirmed by its roll moment (left, negative, from the advancing side's lift)
  and by table 1's cyclic rows.
- Cyclic: with the default control (gain 1, phase 0) cyclic_coeffs(tilt_lon, tilt_lat) =
  (theta1c, theta1s) in its azimuth = (-tilt_lon, tilt_lat); in helicalc's azimuth
  theta1c = tilt_lon, theta1s = -tilt_lat (tilt_lon > 0 lowers the pitch over the nose, tilt_lat
  > 0 lowers it on the advancing side).
- Loads: T = sum dT; the in-plane hub force sums each element's in-plane force dF_t = dQ / r
  (induced and profile drag) along (sin psi, cos psi) in hub axes, so helicalc's H (rearward) is
  -F_hub,x and its Y (advancing side) is +F_hub,y; Q_spin > 0 opposes the rotation (helicalc's
  torque); m_hub_world = R_hub (M_x, M_y, 0), M_x = sum r dT sin psi (roll right positive),
  M_y = sum r dT cos psi (nose up positive).
- Elements: reversed-flow elements (Omega r + v_t_extra <= 0) carry nothing; its LinearPolar
  clips C_L like helicalc's but adds C_D = cd0 + (|alpha| - alpha_stall) past stall (sampled on
  4001 points over +-90 deg). The quasi-static BEM applies Prandtl tip and hub loss (floor 1e-4);
  the Pitt-Peters element kernel applies none, so helicalc runs "prandtl" (tip and root, no
  swirl) against the first and "none" against the second. The Pitt-Peters local inflow is
  lambda_climb + lambda_0 + x (lambda_c cos psi + lambda_s sin psi) in its azimuth: Drees'
  lambda_0 (1 + k_x x cos psi + k_y x sin psi) of helicalc is lambda_c = -k_x lambda_0,
  lambda_s = -k_y lambda_0 there.
- Pitt-Peters steady state: dynbem.relax_inflow (defaults) does not settle at mu <= 0.2 here and
  diverges in hover (the harmonic states' loop gain is about 27 in hover), so the script solves
  tau * d(lambda)/dt = 0 by Newton's method (residual below 3e-16).

What the tables show (numbers at alpha_s = 0 unless said; details in the printed notes):

1. Frames and signs agree: with the same (Glauert uniform) inflow both codes give the same C_T,
   C_Q, H and Y, with the same signs, for shaft tilt and both cyclic components (table 1).
2. Same inflow, same answer: dynbem's blade-element sweep with Glauert's uniform inflow, or with
   Drees' gradients, against helicalc `uniform` / `linear` (no tip loss): C_T within 0.01 % to
   mu 0.2 and 0.2 % at 0.35, C_Q within 0.1 % to mu 0.2 and 1 % at 0.35, C_H 0.15-4 %, C_Y to a
   few 1e-7. All of it is two element rules: dynbem drops the reversed-flow elements and adds
   post-stall drag; helicalc's elements re-integrated with those two rules reproduce dynbem to
   1e-12 % (tables 2a, 2b, 2c).
3. Hover: the mu = 0 rows reproduce benchmarks/compare_peer.py exactly (dynbem C_T 0.005969,
   helicalc matched 0.00581, -2.66 %; C_Q -2.11 %). The whole hover gap is dynbem's: its element
   balance solved exactly without swirl equals helicalc to 0.00 % at 2, 8 and 12 deg; its swirl
   term, a' of the wind-turbine sign (v_t = Omega r (1 + a'), faster, where a helicopter's swirl
   slows the blade's relative flow), adds 2.8 % at 8 deg and 4.3 % at 12 deg; at 2 deg its
   60-step half-relaxed fixed point oscillates without converging on the inboard third of the
   blade and adds 17 % (table 3a).
4. Quasi-static BEM in forward flight: helicalc's C_T is 10 % (mu 0.05) to 65 % (mu 0.3) above
   dynbem's, because dynbem's element balance is the axial one, 4 F lambda (lambda -
   lambda_climb) = sigma_r c_n (lambda^2 + x^2): no mu in the mass flux, the in-plane velocity x
   instead of x + mu sin(psi). Its induced velocity stays at the hover value, so at fixed
   collective its C_T rises 33 % from hover to mu 0.35 where Glauert's (every helicalc model, and
   dynbem's own sweep with Glauert's inflow, table 2a) rises 125-145 %. Below lambda_climb = -0.02
   (alpha_s = -5 deg, mu >= 0.25) dynbem jumps to its windmill root: C_T 0.024, four times hover,
   negative torque and a forward H (tables 3b, 3c).
5. Pitt-Peters: dynbem divides the hub-moment coefficients by its mass-flow parameter twice
   (lambda_s -0.047 where once gives -0.0095 at mu 0.2), and for any upward free stream through
   the disc below twice the hover induced velocity (alpha_s < 0 here) replaces lambda_0 by
   Leishman's axial vortex-ring polynomial whatever the advance ratio, so its C_T stays near
   hover there (0.0074 at mu 0.35 against helicalc's 0.018). Re-solved with the moments
   normalized once and without that override, it is 2.5-11 % below helicalc `linear`: its
   moment feedback puts more inflow on the advancing side of this untrimmed rigid rotor, where
   Drees' k_y = -2 mu puts less (table 4).

Suspected helicalc issue (not fixed here): helicalc.airfoil.polar.LinearPolar.coefficients
wraps alpha into [-pi, pi) and clips a alpha at +-cl_max, so in the reversed-flow circle
(alpha near -180 deg) the section returns C_L = -cl_max, and with cos(phi) < 0 that is an upward
normal force of up to 1.19 q c, where a thin aerofoil in reversed flow (C_L ~ a (alpha + pi))
gives a small downward one (helicalc's own bundled NACA 0012 table, trailing edge first past
90 deg, gives C_L = +0.375 at -175 deg where LinearPolar gives -1.2). Table 2c: +0.15 % C_T,
-0.26 % C_Q, +2.0 % C_H at mu 0.35 (4.9 % of the elements reversed).
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

try:
    import dynbem
    from dynbem.rotor_definition import BladeGeometry, LinearPolarParameters, RotorDefinition
except ImportError:  # pragma: no cover - the peer is optional
    sys.exit("compare_peer_forward.py needs the peer code: pip install dynbem==0.8.0 (see the module docstring)")

from helicalc.airfoil.polar import LinearPolar
from helicalc.atmosphere import isa
from helicalc.rotor import Rotor
from helicalc.theory.bemt import BemtOptions
from helicalc.theory.forward import BladeFlap, ForwardConditions, ForwardOptions, solve_forward
from helicalc.theory.forward.inflow import LinearInflow

ATM = isa(0.0)
RHO = float(ATM.density)
SOUND = float(ATM.speed_of_sound)
STATIONS = 100
AZIMUTHS = 36  # both codes' default
COLLECTIVE_DEG = 8.0
SHAFT_ANGLES_DEG = (-5.0, 0.0, 5.0)
ADVANCE_RATIOS = (0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35)
SMOKE_POINTS = ((0.0, 0.0), (0.2, 5.0), (0.35, -5.0))  # (mu, alpha_s [deg]) of --smoke: hover, both branches

# The Caradonna-Tung-like rotor of benchmarks/compare_peer.py (its first rotor), untwisted:
# blades, R [m], root cutout [m], chord [m], rpm, lift slope [1/rad], cl_max, cd0
BLADES, RADIUS, CUTOUT, CHORD, RPM, SLOPE, CL_MAX, CD0 = 2, 1.143, 0.19, 0.1905, 1250.0, 6.07, 1.2, 0.0081
OMEGA = RPM * math.pi / 30.0
TIP = OMEGA * RADIUS
DISC = math.pi * RADIUS**2
FORCE = RHO * DISC * TIP**2  # C_T = T / FORCE, C_Q = Q / (FORCE R)
STALL = CL_MAX / SLOPE  # [rad] dynbem's alpha_stall: the same clip of C_L as helicalc's LinearPolar
MU_T_FLOOR = 0.05  # dynbem's floor on the Pitt-Peters L-matrix mass flow (its common.rs)


# ----------------------------------------------------------------------------- dynbem


def peer_definition(tip_loss: bool) -> RotorDefinition:
    blade = BladeGeometry(n_blades=BLADES, radius_m=RADIUS, root_cutout_m=CUTOUT, chord_m=CHORD, twist_deg=0.0,
                          n_elements=STATIONS, tip_loss=tip_loss)
    airfoil = LinearPolarParameters(CL0=0.0, CL_alpha_per_rad=SLOPE, CD0=CD0, alpha_stall_deg=math.degrees(STALL))
    return RotorDefinition(blade=blade, airfoil=airfoil)


def hub_rotation(alpha_s: float) -> np.ndarray:
    """dynbem's R_hub (hub -> NED world) of a shaft tilted forward by alpha_s [rad] (nose down
    positive, helicalc's shaft angle): a pitch of -alpha_s about the world y axis (east), so the
    hub z axis (down the shaft) is (-sin a, 0, cos a) and the thrust -T z_hub leans forward."""
    c, s = math.cos(-alpha_s), math.sin(-alpha_s)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def peer_inputs(mu: float, alpha_s: float, theta1c: float = 0.0, theta1s: float = 0.0,
                collective_deg: float = COLLECTIVE_DEG) -> dynbem.RotorInputs:
    """dynbem's inputs for helicalc's point: flight along +x (north) at V = mu Omega R / cos(alpha_s),
    still air. helicalc's cyclic (psi = 0 over the tail) becomes dynbem's (psi = 0 over the nose,
    the same sense of rotation): theta1c_dyn = -theta1c, theta1s_dyn = -theta1s, and with the
    default control (gain 1, phase 0) cyclic_coeffs(tilt_lon, tilt_lat) = (-tilt_lon, tilt_lat),
    so tilt_lon = theta1c and tilt_lat = -theta1s."""
    speed = mu * TIP / math.cos(alpha_s)
    return dynbem.RotorInputs(collective_rad=math.radians(collective_deg), tilt_lon=theta1c, tilt_lat=-theta1s,
                              R_hub=hub_rotation(alpha_s), v_hub_world=np.array([speed, 0.0, 0.0]),
                              wind_world=np.zeros(3), omega_rad_s=OMEGA, rho_kg_m3=RHO)


def peer_loads(result, alpha_s: float) -> dict:
    """dynbem's result in helicalc's shaft axes and signs: C_T along the shaft (up), C_H toward
    the tail (rearward), C_Y toward the advancing side (east, +y, for flight north with the
    rotor turning counter-clockwise seen from above), C_Q; and the hub moments C_Mx (roll, right
    positive) and C_My (pitch, nose up positive) in hub axes."""
    rot = hub_rotation(alpha_s)
    force = rot.T @ np.asarray(result.F_world)  # hub axes: x forward (nose), y east, z down the shaft
    moment = rot.T @ np.asarray(result.m_hub_world)
    return {"ct": -force[2] / FORCE, "ch": -force[0] / FORCE, "cy": force[1] / FORCE,
            "cq": result.Q_spin / (FORCE * RADIUS), "cmx": moment[0] / (FORCE * RADIUS),
            "cmy": moment[1] / (FORCE * RADIUS), "fx_world": float(np.asarray(result.F_world)[0])}


class PeerPittPeters:
    """dynbem's Pitt-Peters model (no tip or root loss: its element kernel has none), used two ways:
    as a blade-element sweep at a prescribed inflow state (lambda_0, lambda_c, lambda_s), whose
    local inflow is lambda_climb + lambda_0 + x (lambda_c cos psi + lambda_s sin psi) in dynbem's
    azimuth, and as the Pitt-Peters model proper, whose steady state is found here by Newton's
    method on tau * d(lambda)/dt = lambda_ss - lambda (dynbem.relax_inflow with its defaults does
    not settle at mu <= 0.2 and diverges in hover: the harmonics' loop gain is about 27 there, see the notes)."""

    def __init__(self):
        self.model = dynbem.create_aero(peer_definition(tip_loss=False), "pitt_peters", n_psi_elements=AZIMUTHS)
        self.blank = self.model.initial_rotor_state()

    def evaluate(self, inputs, state):
        st = self.blank.from_array(np.asarray(state, dtype=float))
        result, rate = self.model.compute_forces(inputs, st)
        taus = np.asarray(self.model.inflow_taus(inputs, st))
        return result, taus * np.asarray(rate.to_array())

    def sweep(self, mu, alpha_s, state, theta1c=0.0, theta1s=0.0):
        """Loads (peer_loads) at a prescribed inflow state."""
        return peer_loads(self.evaluate(peer_inputs(mu, alpha_s, theta1c, theta1s), state)[0], alpha_s)

    def glauert(self, mu, alpha_s, drees=False, theta1c=0.0, theta1s=0.0):
        """dynbem's sweep with Glauert's uniform inflow (lambda_c = lambda_s = 0), or Drees' linear
        inflow (helicalc's k_x, k_y, in dynbem's azimuth lambda_c = -k_x lambda_0,
        lambda_s = -k_y lambda_0), lambda_0 from 2 lambda_0 sqrt(mu^2 + lambda^2) = C_T."""
        lam_c = mu * math.tan(alpha_s)

        def state(lam0):
            if not drees:
                return [lam0, 0.0, 0.0]
            k_x, k_y = LinearInflow.gradients(mu, lam_c + lam0)
            return [lam0, -k_x * lam0, -k_y * lam0]

        def residual(lam0):
            ct = self.sweep(mu, alpha_s, state(lam0), theta1c, theta1s)["ct"]
            return 2.0 * lam0 * math.hypot(mu, lam_c + lam0) - ct

        a, b = 0.04, 0.05
        fa, fb = residual(a), residual(b)
        for _ in range(40):  # secant
            c = b - fb * (b - a) / (fb - fa)
            a, fa, b, fb = b, fb, c, residual(c)
            if abs(b - a) < 1e-13:
                break
        out = self.sweep(mu, alpha_s, state(b), theta1c, theta1s)
        out["state"] = np.array(state(b))
        return out

    def steady(self, mu, alpha_s, normalization="dynbem"):
        """The Pitt-Peters steady state: normalization "dynbem" is the model's own (its
        derivative driven to zero); "once" re-solves dynbem's steady-state equations with the hub
        moment coefficients normalized once, C_M = M / (rho A (Omega R)^2 R), as Pitt and Peters
        write them (dynbem divides them by its mass-flow parameter a second time)."""
        inputs = peer_inputs(mu, alpha_s)

        def residual(x):
            result, r = self.evaluate(inputs, x)
            if normalization == "dynbem":
                return r
            loads = peer_loads(result, alpha_s)
            lam_climb = mu * math.tan(alpha_s)
            lam_total = lam_climb + x[0]
            mu_mf = max(math.hypot(mu, lam_total), 1e-2)
            mu_t = max(mu_mf, MU_T_FLOOR)
            chi = math.atan2(mu, abs(lam_total) + 1e-6)
            l_off = 15.0 * math.pi / 64.0 * math.tan(0.5 * chi)
            l_cc = 4.0 * math.cos(chi) / (1.0 + math.cos(chi))
            l_ss = 4.0 / (1.0 + math.cos(chi))
            target = [loads["ct"] / (2.0 * mu_mf) + l_off * loads["cmy"] / mu_t,
                      (-l_off * loads["ct"] + l_cc * loads["cmy"]) / mu_t, l_ss * loads["cmx"] / mu_t]
            return np.array(target) - x

        x = np.array([0.05, 0.0, 0.0])
        for _ in range(60):
            r = residual(x)
            jac = np.empty((3, 3))
            for j in range(3):
                xp = x.copy()
                xp[j] += 1e-7
                jac[:, j] = (residual(xp) - r) / 1e-7
            dx = np.linalg.solve(jac, -r)
            x = x + dx
            if np.max(np.abs(dx)) < 1e-13:
                break
        out = peer_loads(self.evaluate(inputs, x)[0], alpha_s)
        out["state"] = x
        out["residual"] = float(np.max(np.abs(residual(x))))
        return out


def peer_quasi_static(points, collective_deg=COLLECTIVE_DEG):
    """dynbem's quasi-static BEM (Prandtl tip and hub loss) at (mu, alpha_s) points."""
    model = dynbem.create_aero(peer_definition(tip_loss=True), "quasi_static", n_psi_elements=AZIMUTHS)
    state = model.initial_rotor_state()
    return [peer_loads(model.compute_forces(peer_inputs(mu, a, collective_deg=collective_deg), state)[0], a)
            for mu, a in points]


# ----------------------------------------------------------------------------- a replica of dynbem's QS BEM


def _dynbem_polar(alpha):
    """dynbem's LinearPolar: C_L = a alpha clipped at cl_max, C_D = cd0 + (|alpha| - alpha_stall)
    past stall (helicalc's LinearPolar keeps cd0); tabulated by dynbem on [-pi/2, pi/2] and held
    beyond."""
    a = np.clip(alpha, -0.5 * np.pi, 0.5 * np.pi)
    stalled = np.abs(a) >= STALL
    cl = np.where(stalled, np.sign(a) * CL_MAX, SLOPE * a)
    cd = np.where(stalled, CD0 + np.abs(a) - STALL, CD0)
    return cl, cd


def _prandtl(x, x_hub, abs_sin):
    tiny = abs_sin < 1e-9
    s = np.where(tiny, 1.0, abs_sin)
    tip = np.where(tiny | (x >= 1.0), 1.0,
                   2 / np.pi * np.arccos(np.minimum(1.0, np.exp(-BLADES / 2 * (1 - x) / (x * s)))))
    hub = np.where(tiny | (x <= x_hub), 1.0,
                   2 / np.pi * np.arccos(np.minimum(1.0, np.exp(-BLADES / 2 * (x - x_hub) / (x_hub * s)))))
    return np.maximum(tip * hub, 1e-4)


HELICOPTER_BRANCH = -0.02  # [-] lambda_climb above which dynbem 0.8.0 takes the helicopter root (found here)


def _element_grid():
    n = STATIONS
    dr = (RADIUS - CUTOUT) / n
    r = (CUTOUT + (np.arange(n) + 0.5) * dr)[None, :]
    psi = 2 * np.pi * np.arange(AZIMUTHS)[:, None] / AZIMUTHS  # dynbem's azimuth, 0 over the nose
    return dr, r, psi


def _totals(lam, ap, r, psi, dr, vt_extra, theta, live):
    va, vt = lam * TIP, OMEGA * r * (1 + ap) + vt_extra
    phi = np.arctan2(va, vt)
    cl, cd = _dynbem_polar(theta - phi)
    q = 0.5 * RHO * (va**2 + vt**2) * CHORD * dr * BLADES
    dt = np.where(live, q * (cl * np.cos(phi) - cd * np.sin(phi)), 0.0)
    dft = np.where(live, q * (cl * np.sin(phi) + cd * np.cos(phi)), 0.0)
    thrust = dt.sum(axis=1).mean()
    torque = (dft * r).sum(axis=1).mean()
    h = -(dft * np.sin(psi)).sum(axis=1).mean()  # rearward: -(hub x component)
    return thrust / FORCE, torque / (FORCE * RADIUS), h / FORCE


def replica_quasi_static(mu, alpha_s, swirl=True, collective_deg=COLLECTIVE_DEG):
    """dynbem's quasi-static BEM re-written in numpy from its published source (mcroomp/dynbem,
    dynbem_rs/src/quasi_static_bem.rs, solve_bem_element; bem_common.rs, the psi-loop): per
    element, 60 fixed-point steps (half relaxed, tolerance 1e-7) on the axial momentum quadratic
    4 F lambda (lambda - lambda_climb) = sigma_r c_n (lambda^2 + x^2), sigma_r = b c / (2 pi r),
    with the swirl factor a' = 1 / (4 F sin(phi) cos(phi) / (sigma_r c_t) - 1) in
    v_t = Omega r (1 + a') + v_t_extra; elements with Omega r + v_t_extra <= 0 skipped. Its root
    choice: the positive root from lambda = 0.03 when lambda_climb >= HELICOPTER_BRANCH (the
    published source says lambda_climb >= 0; 0.8.0 behaves as -0.02, found by experiment), the
    negative (windmill) root below. swirl=False drops a'. Returns (C_T, C_Q, C_H) in
    helicalc's signs."""
    dr, r, psi = _element_grid()
    x = r / RADIUS
    x_hub = CUTOUT / RADIUS
    sigma = BLADES * CHORD / (2 * np.pi * r)
    theta = math.radians(collective_deg)
    lam_c = mu * math.tan(alpha_s)
    helicopter = lam_c >= HELICOPTER_BRANCH
    vt_extra = -mu * TIP * np.sin(psi)  # in-plane relative wind -V cos(a) along the hub x axis
    live = np.broadcast_to(OMEGA * r + vt_extra > 0, np.broadcast_shapes(r.shape, psi.shape))
    shape = live.shape
    lam = np.full(shape, max(lam_c + 0.03, 0.02) if helicopter else min(lam_c * 0.85, -0.02))
    ap = np.zeros(shape)
    active = live.copy()
    for _ in range(60):
        vt = OMEGA * r * (1 + ap) + vt_extra
        active &= vt >= 1e-9
        phi = np.arctan2(lam * TIP, vt)
        cl, cd = _dynbem_polar(theta - phi)
        s, c = np.sin(phi), np.cos(phi)
        f = _prandtl(x, x_hub, np.abs(s))
        cn, ct = cl * c - cd * s, cl * s + cd * c
        k = sigma * cn / (4 * f)
        with np.errstate(invalid="ignore", divide="ignore"):
            sq = np.sqrt(np.maximum(lam_c**2 - 4 * (k - 1) * k * x * x, 0.0))
            r1, r2 = (-lam_c + sq) / (2 * (k - 1)), (-lam_c - sq) / (2 * (k - 1))
            quad = np.where(r2 > 0, r2, r1) if helicopter else np.where(r1 < 0, r1, r2)
            near = np.abs(k - 1) <= 1e-6
            lin = -k * x * x / lam_c if abs(lam_c) > 1e-8 else x * np.sqrt(np.maximum(k, 0))
            new = np.clip(np.where(near, lin, quad), -2.0, 2.0)
            sc = s * c
            den = 4 * f * sc / (sigma * ct) - 1
            ap_new = np.where((np.abs(sc) > 1e-8) & (np.abs(ct) > 1e-10),
                              np.clip(np.where(np.abs(den) > 1e-8, 1 / den, 0.0), -0.5, 0.5), 0.0)
        if not swirl:
            ap_new = np.zeros(shape)
        done = (np.abs(new - lam) < 1e-7) & (np.abs(ap_new - ap) < 1e-7)
        lam = np.where(active, 0.5 * lam + 0.5 * new, lam)
        ap = np.where(active, 0.5 * ap + 0.5 * ap_new, ap)
        active &= ~done
        if not active.any():
            break
    return _totals(lam, ap, r, psi, dr, vt_extra, theta, live)


def exact_quasi_static(mu, alpha_s, collective_deg=COLLECTIVE_DEG):
    """dynbem's element balance 4 F lambda (lambda - lambda_climb) = sigma_r c_n (lambda^2 + x^2)
    solved exactly (bisection on its positive root, the helicopter branch), without swirl: the
    axial-momentum model of dynbem's quasi-static BEM freed of its iteration and swirl terms."""
    dr, r, psi = _element_grid()
    x = r / RADIUS
    sigma = BLADES * CHORD / (2 * np.pi * r)
    theta = math.radians(collective_deg)
    lam_c = mu * math.tan(alpha_s)
    vt_extra = -mu * TIP * np.sin(psi)
    vt = np.broadcast_to(OMEGA * r + vt_extra, np.broadcast_shapes(r.shape, psi.shape))
    live = vt > 0

    def balance(lam):
        phi = np.arctan2(lam * TIP, vt)
        cl, cd = _dynbem_polar(theta - phi)
        s, c = np.sin(phi), np.cos(phi)
        return 4 * _prandtl(x, CUTOUT / RADIUS, np.abs(s)) * lam * (lam - lam_c) - sigma * (cl * c - cd * s) * (
            lam**2 + x**2)

    lo, hi = np.full(vt.shape, 1e-9), np.full(vt.shape, 0.6)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        neg = balance(mid) < 0
        lo, hi = np.where(neg, mid, lo), np.where(neg, hi, mid)
    return _totals(0.5 * (lo + hi), 0.0, r, psi, dr, vt_extra, theta, live)


# ----------------------------------------------------------------------------- helicalc


def rotor() -> Rotor:
    return Rotor.linear(BLADES, RADIUS, CUTOUT, CHORD, 0.0, LinearPolar(lift_slope=SLOPE, cl_max=CL_MAX, cd0=CD0))


def ours(inflow, losses, points, theta1c=0.0, theta1s=0.0, keep_elements=False, collective_deg=COLLECTIVE_DEG):
    """helicalc's solve_forward, rigid non-flapping blade, all points in one call; losses
    "prandtl" (tip and root, as dynbem's quasi-static BEM) or "none" (as its Pitt-Peters)."""
    rot = rotor()
    mu = np.array([p[0] for p in points])
    alpha = np.array([p[1] for p in points])
    bemt = BemtOptions(stations=STATIONS, swirl=False, tip_loss=losses, root_loss=losses)
    options = ForwardOptions(azimuths=AZIMUTHS, inflow=inflow, flapping="none", bemt=bemt)
    cond = ForwardConditions.broadcast(mu * TIP / np.cos(alpha), 0.0, alpha, OMEGA, RHO, SOUND)
    sol = solve_forward(rot, cond, math.radians(collective_deg), theta1c, theta1s, options, BladeFlap.of(rot),
                        keep_elements=keep_elements)
    assert np.all(sol.converged), f"helicalc did not converge ({inflow}, {losses})"
    out = {"ct": sol.ct, "cq": sol.cp, "ch": sol.h_force / FORCE, "cy": sol.y_force / FORCE, "sol": sol}
    return out


def element_loads(sol, alpha_s, theta1c=0.0, theta1s=0.0, rules="helicalc"):
    """helicalc's elements (u_T, lambda_i on its grid) integrated again in numpy: rules
    "helicalc" (every element, C_D = cd0) must give helicalc's loads back; "dynbem" skips the
    reversed-flow elements (u_T <= 0) and adds dynbem's post-stall drag; "helicalc, reversed flow
    skipped" only skips them. (C_T, C_Q, C_H, C_Y), each (P,)."""
    el = sol.elements
    psi = el["azimuth"][None, :, None]  # the grid's azimuths (azimuths,), against the (P, azimuths, stations) arrays
    x = el["r_over_r"][None, None, :]
    u_t = el["u_t"]
    mu = sol.advance_ratio[:, None, None]
    lam_c = mu * np.tan(np.asarray(alpha_s))[:, None, None]
    u_p = lam_c + el["lambda_i"]
    theta = math.radians(COLLECTIVE_DEG) + theta1c * np.cos(psi) + theta1s * np.sin(psi)
    phi = np.arctan2(u_p, u_t)
    if rules.startswith("helicalc"):
        alpha = (theta - phi + np.pi) % (2 * np.pi) - np.pi
        cl, cd = np.clip(SLOPE * alpha, -CL_MAX, CL_MAX), np.full(alpha.shape, CD0)
        live = np.ones(u_t.shape, dtype=bool) if rules == "helicalc" else u_t > 0
    else:
        cl, cd = _dynbem_polar(theta - phi)
        live = u_t > 0
    dr = (1.0 - CUTOUT / RADIUS) / STATIONS
    q = 0.5 * (u_t**2 + u_p**2) * CHORD / RADIUS * dr * BLADES / math.pi  # over rho pi R^2 (Omega R)^2
    fz = np.where(live, q * (cl * np.cos(phi) - cd * np.sin(phi)), 0.0)
    fx = np.where(live, q * (cl * np.sin(phi) + cd * np.cos(phi)), 0.0)
    mean = lambda a: a.sum(axis=2).mean(axis=1)
    return mean(fz), mean(fx * x), mean(fx * np.sin(psi)), mean(-fx * np.cos(psi))


# ----------------------------------------------------------------------------- tables


def pct(a, b):
    """(a / b - 1) in per cent, blank where b is (numerically) zero."""
    return "" if abs(b) < 1e-12 else f"{(a / b - 1) * 100:+.2f} %"


def g(v, digits=5):
    return f"{v:.{digits}g}"


def points_grid(smoke=False):
    """(mu, alpha_s [rad]) of the tables: every shaft angle x advance ratio, or SMOKE_POINTS."""
    if smoke:
        return [(mu, math.radians(a)) for mu, a in SMOKE_POINTS]
    return [(mu, math.radians(a)) for a in SHAFT_ANGLES_DEG for mu in ADVANCE_RATIOS]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true",
                        help="three points and one hover collective: that the script runs (a few seconds)")
    smoke = parser.parse_args().smoke
    start = time.perf_counter()
    from importlib.metadata import version as dist_version

    print(f"helicalc vs dynbem {dist_version('dynbem')} in forward flight: {BLADES} blades, R = {RADIUS} m, "
          f"root cutout {CUTOUT} m, chord {CHORD} m, untwisted, {RPM:g} rpm, collective {COLLECTIVE_DEG:g} deg, "
          f"no cyclic, rigid blades (no flapping), C_L = {SLOPE} alpha clipped at {CL_MAX}, C_D = {CD0}, "
          f"sea level, {STATIONS} stations x {AZIMUTHS} azimuths in both codes. Shaft angle alpha_s "
          f"positive nose down; C_H rearward, C_Y toward the advancing side (helicalc's signs).\n")
    pts = points_grid(smoke)
    pp = PeerPittPeters()

    # ------------------------------------------------------------- 1. frames and signs
    print("**1. Frames and signs** (mu = 0.2: dynbem's blade-element sweep with Glauert uniform inflow "
          "solved here, against helicalc `uniform`, both without tip loss; cyclic given to helicalc as "
          "theta1c/theta1s and to dynbem as tilt_lon = theta1c, tilt_lat = -theta1s)\n")
    print("| case | C_T dynbem | C_T helicalc | C_Q dynbem | C_Q helicalc | C_H dynbem | C_H helicalc "
          "| C_Y dynbem | C_Y helicalc | world F_x dynbem [N] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    cases = (("alpha_s 0, no cyclic", 0.0, 0.0, 0.0), ("alpha_s +5 (nose down)", 5.0, 0.0, 0.0),
             ("alpha_s -5 (nose up)", -5.0, 0.0, 0.0), ("theta1s -2 deg (less pitch, advancing side)", 0.0, 0.0, -2.0),
             ("theta1c +2 deg (more pitch over the tail)", 0.0, 2.0, 0.0))
    for name, a_deg, t1c, t1s in cases:
        a, c1, s1 = math.radians(a_deg), math.radians(t1c), math.radians(t1s)
        p = pp.glauert(0.2, a, theta1c=c1, theta1s=s1)
        h = ours("uniform", "none", [(0.2, a)], c1, s1)
        print(f"| {name} | {g(p['ct'])} | {g(h['ct'][0])} | {g(p['cq'])} | {g(h['cq'][0])} | {g(p['ch'])} "
              f"| {g(h['ch'][0])} | {g(p['cy'], 3)} | {g(h['cy'][0], 3)} | {p['fx_world']:+.1f} |")
    print()

    # ------------------------------------------------------------- 2. same inflow model
    for drees, inflow in ((False, "uniform"), (True, "linear")):
        print(f"**2{'b' if drees else 'a'}. Same inflow in both codes: Glauert's uniform lambda_0"
              f"{' with Drees gradients (helicalc `linear`)' if drees else ' (helicalc `uniform`)'}**, "
              "no tip loss; dynbem = its Pitt-Peters blade-element sweep at that inflow (lambda_0 solved "
              "here from its own C_T). Last column: helicalc's elements integrated again with dynbem's two "
              "element rules (reversed flow skipped, post-stall drag) against dynbem's sweep at helicalc's own "
              "inflow, worst of C_T, C_Q, C_H.\n")
        print("| alpha_s [deg] | mu | C_T dynbem | C_T helicalc | diff | C_Q dynbem | C_Q helicalc | diff "
              "| C_H dynbem | C_H helicalc | diff | C_Y dynbem | C_Y helicalc | re-integrated: worst diff |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        h = ours(inflow, "none", pts, keep_elements=True)
        alphas = np.array([p[1] for p in pts])
        reint = element_loads(h["sol"], alphas, rules="dynbem")
        for i, (mu, a) in enumerate(pts):
            p = pp.glauert(mu, a, drees=drees)
            # dynbem's sweep at helicalc's own inflow, for the re-integration check
            lam0 = float(h["sol"].inflow_ratio[i] - mu * math.tan(a))
            if drees:
                k_x, k_y = LinearInflow.gradients(mu, mu * math.tan(a) + lam0)
                st = [lam0, -k_x * lam0, -k_y * lam0]
            else:
                st = [lam0, 0.0, 0.0]
            same = pp.sweep(mu, a, st)
            worst = max(abs(reint[0][i] / same["ct"] - 1), abs(reint[1][i] / same["cq"] - 1),
                        abs(reint[2][i] - same["ch"]) / max(abs(same["ch"]), 1e-5)) * 100
            print(f"| {math.degrees(a):+g} | {mu:.2f} | {g(p['ct'])} | {g(h['ct'][i])} | {pct(h['ct'][i], p['ct'])} "
                  f"| {g(p['cq'])} | {g(h['cq'][i])} | {pct(h['cq'][i], p['cq'])} "
                  f"| {g(p['ch'], 4)} | {g(h['ch'][i], 4)} | {pct(h['ch'][i], p['ch'])} "
                  f"| {g(p['cy'], 3)} | {g(h['cy'][i], 3)} | {worst:.1e} % |")
        print()

    # reversed-flow share in helicalc
    print("**2c. What the reversed-flow elements carry in helicalc** (`uniform`, no tip loss; helicalc's loads "
          "minus the same elements integrated with u_T <= 0 skipped; LinearPolar's C_L there is -cl_max)\n")
    print("| alpha_s [deg] | mu | reversed share of the disc | dC_T / C_T | dC_Q / C_Q | dC_H / C_H |")
    print("|---:|---:|---:|---:|---:|---:|")
    h = ours("uniform", "none", pts, keep_elements=True)
    alphas = np.array([p[1] for p in pts])
    full = element_loads(h["sol"], alphas, rules="helicalc")
    check = max(np.max(np.abs(full[0] / h["ct"] - 1)), np.max(np.abs(full[1] / h["cq"] - 1)))
    fwd = element_loads(h["sol"], alphas, rules="helicalc, reversed flow skipped")
    reversed_share = h["sol"].elements["reversed"].mean(axis=(1, 2))
    for i, (mu, a) in enumerate(pts):
        if mu < 0.2:
            continue
        print(f"| {math.degrees(a):+g} | {mu:.2f} | {reversed_share[i]:.3f} | {pct(full[0][i], fwd[0][i])} "
              f"| {pct(full[1][i], fwd[1][i])} | {pct(full[2][i], fwd[2][i])} |")
    print(f"\n(the numpy re-integration with helicalc's rules reproduces helicalc's C_T and C_Q to {check:.1e})\n")

    # ------------------------------------------------------------- 3. quasi-static BEM
    print("**3a. Hover (mu = 0): dynbem's quasi-static BEM against helicalc's axial BEMT** (the `matched` "
          "setting of benchmarks/compare_peer.py: Prandtl tip and root loss, no swirl). replica: dynbem's element "
          "solver in numpy; `no swirl`: without its a' term; `exact`: its element balance solved exactly, no "
          "swirl.\n")
    print("| collective [deg] | C_T dynbem | replica | replica, no swirl | exact | helicalc | diff vs dynbem "
          "| diff vs exact |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for theta in (8.0,) if smoke else (2.0, 8.0, 12.0):
        p = peer_quasi_static([(0.0, 0.0)], theta)[0]
        rep = replica_quasi_static(0.0, 0.0, True, theta)[0]
        ns = replica_quasi_static(0.0, 0.0, False, theta)[0]
        ex = exact_quasi_static(0.0, 0.0, theta)[0]
        h = ours("annulus", "prandtl", [(0.0, 0.0)], collective_deg=theta)["ct"][0]
        print(f"| {theta:g} | {g(p['ct'])} | {g(rep)} | {g(ns)} | {g(ex)} | {g(h)} | {pct(h, p['ct'])} "
              f"| {pct(h, ex)} |")
    print()

    qs = peer_quasi_static(pts)
    hl = {m: ours(m, "prandtl", pts) for m in ("annulus", "uniform", "linear")}
    exact = [exact_quasi_static(mu, a) for mu, a in pts]
    worst_replica = 0.0
    flagged = []
    for i, (mu, a) in enumerate(pts):
        rep = replica_quasi_static(mu, a)
        dev = max(abs(rep[0] / qs[i]["ct"] - 1), abs(rep[1] / qs[i]["cq"] - 1))
        if mu * math.tan(a) >= HELICOPTER_BRANCH:
            worst_replica = max(worst_replica, dev)
        else:
            flagged.append(i)
    print("**3b. Forward flight: dynbem's quasi-static BEM against helicalc, C_T**, Prandtl tip and root loss in "
          "both, helicalc without swirl. `exact`: dynbem's axial element balance solved exactly without swirl "
          "(helicopter branch). Rows marked * have lambda_climb < -0.02, where dynbem switches to its "
          "windmill root.\n")
    print("| alpha_s [deg] | mu | C_T dynbem | exact | helicalc annulus | diff vs dynbem | diff vs exact "
          "| helicalc uniform | diff vs dynbem | helicalc linear | diff vs dynbem |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    an, un, li = hl["annulus"], hl["uniform"], hl["linear"]
    for i, (mu, a) in enumerate(pts):
        p, ex = qs[i], exact[i]
        mark = " *" if i in flagged else ""
        print(f"| {math.degrees(a):+g} | {mu:.2f}{mark} | {g(p['ct'])} | {g(ex[0])} | {g(an['ct'][i])} "
              f"| {pct(an['ct'][i], p['ct'])} | {pct(an['ct'][i], ex[0])} | {g(un['ct'][i])} "
              f"| {pct(un['ct'][i], p['ct'])} | {g(li['ct'][i])} | {pct(li['ct'][i], p['ct'])} |")
    print(f"\n(the numpy replica reproduces dynbem's C_T and C_Q to {worst_replica:.1e} at every point with "
          f"lambda_climb >= -0.02, and the hover table above to the digits shown)\n")
    print("**3c. Same points, C_Q and C_H**\n")
    print("| alpha_s [deg] | mu | C_Q dynbem | exact | helicalc annulus | diff vs dynbem | diff vs exact "
          "| helicalc uniform | C_H dynbem | exact | helicalc annulus | helicalc uniform |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for i, (mu, a) in enumerate(pts):
        p, ex = qs[i], exact[i]
        mark = " *" if i in flagged else ""
        print(f"| {math.degrees(a):+g} | {mu:.2f}{mark} | {g(p['cq'])} | {g(ex[1])} | {g(an['cq'][i])} "
              f"| {pct(an['cq'][i], p['cq'])} | {pct(an['cq'][i], ex[1])} | {g(un['cq'][i])} "
              f"| {g(p['ch'], 4)} | {g(ex[2], 4)} | {g(an['ch'][i], 4)} | {g(un['ch'][i], 4)} |")
    print()

    # ------------------------------------------------------------- 4. Pitt-Peters
    lin = ours("linear", "none", pts)
    uni = ours("uniform", "none", pts)
    print("**4. dynbem's Pitt-Peters (steady state) against helicalc**, no tip loss in either. `once`: "
          "dynbem's steady-state equations re-solved with the hub moments normalized once (as Pitt and "
          "Peters); lambda_c, lambda_s in dynbem's azimuth (0 over the nose): Drees' are -k_x lambda_0, "
          "-k_y lambda_0.\n")
    print("| alpha_s [deg] | mu | C_T PP | C_T PP once | C_T helicalc linear | diff vs PP | diff vs once "
          "| C_T helicalc uniform | C_Q PP | C_Q PP once | C_Q helicalc linear | C_H PP | C_H helicalc linear "
          "| C_Y PP | C_Y helicalc linear | lambda_0, c, s PP | PP once | helicalc linear (Drees) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|")
    worst_own = 0.0
    for i, (mu, a) in enumerate(pts):
        p = pp.steady(mu, a, "dynbem")
        o = pp.steady(mu, a, "once")
        worst_own = max(worst_own, p["residual"])
        lam0 = float(lin["sol"].inflow_ratio[i] - mu * math.tan(a))
        k_x, k_y = LinearInflow.gradients(mu, lin["sol"].inflow_ratio[i])
        fmt = lambda s: ", ".join(f"{v:+.4f}" for v in s)
        print(f"| {math.degrees(a):+g} | {mu:.2f} | {g(p['ct'])} | {g(o['ct'])} | {g(lin['ct'][i])} "
              f"| {pct(lin['ct'][i], p['ct'])} | {pct(lin['ct'][i], o['ct'])} | {g(uni['ct'][i])} | {g(p['cq'])} "
              f"| {g(o['cq'])} | {g(lin['cq'][i])} | {g(p['ch'], 4)} | {g(lin['ch'][i], 4)} | {g(p['cy'], 3)} "
              f"| {g(lin['cy'][i], 3)} | {fmt(p['state'])} | {fmt(o['state'])} "
              f"| {fmt([lam0, -k_x * lam0, -k_y * lam0])} |")
    print(f"\n(dynbem's own Pitt-Peters derivative at the steady states above: at most {worst_own:.1e})\n")
    print(pitt_peters_evidence(pp))

    print(NOTES)
    print(f"\n(run time {time.perf_counter() - start:.1f} s)")


def pitt_peters_evidence(pp: PeerPittPeters) -> str:
    """Two checks on dynbem's Pitt-Peters steady states: the harmonics follow its L-matrix with
    the hub moments divided by the mass-flow parameter twice; the alpha_s < 0 points carry
    Leishman's axial vortex-ring polynomial as lambda_0."""
    lines = []
    for mu, a_deg in ((0.2, 0.0), (0.2, 5.0)):
        a = math.radians(a_deg)
        st = pp.steady(mu, a)
        x = st["state"]
        lam = mu * math.tan(a) + x[0]
        mu_mf = math.hypot(mu, lam)
        chi = math.atan2(mu, abs(lam))
        l_off = 15 * math.pi / 64 * math.tan(chi / 2)
        l_cc, l_ss = 4 * math.cos(chi) / (1 + math.cos(chi)), 4 / (1 + math.cos(chi))
        once = [st["ct"] / (2 * mu_mf) + l_off * st["cmy"] / mu_mf, (-l_off * st["ct"] + l_cc * st["cmy"]) / mu_mf,
                l_ss * st["cmx"] / mu_mf]
        twice = [st["ct"] / (2 * mu_mf) + l_off * st["cmy"] / mu_mf**2,
                 (-l_off * st["ct"] + l_cc * st["cmy"] / mu_mf) / mu_mf, l_ss * st["cmx"] / mu_mf**2]
        lines.append(f"- mu {mu}, alpha_s {a_deg:+g}: dynbem's state (lambda_0, lambda_c, lambda_s) = "
                     f"({x[0]:+.5f}, {x[1]:+.5f}, {x[2]:+.5f}); its L-matrix targets with C_L, C_M "
                     f"(= M / (rho A (Omega R)^2 R)) divided by mu_T once: ({once[0]:+.5f}, {once[1]:+.5f}, "
                     f"{once[2]:+.5f}); divided twice: ({twice[0]:+.5f}, {twice[1]:+.5f}, {twice[2]:+.5f})")
    for mu in (0.1, 0.3):
        a = math.radians(-5.0)
        st = pp.steady(mu, a)
        lam_h = math.sqrt(st["ct"] / 2)
        l2 = -mu * math.tan(a) / lam_h
        vrs = lam_h * (1 + 1.125 * l2 - 1.372 * l2**2 + 1.718 * l2**3 - 0.655 * l2**4)
        lines.append(f"- mu {mu}, alpha_s -5: dynbem's lambda_0 = {st['state'][0]:.5f}; Leishman's vortex-ring "
                     f"polynomial at V_descent / v_h = {l2:.3f}: {vrs:.5f}; Glauert's C_T / (2 mu_T): "
                     f"{st['ct'] / (2 * math.hypot(mu, mu * math.tan(a) + st['state'][0])):.5f}")
    return "Evidence for the Pitt-Peters notes:\n\n" + "\n".join(lines) + "\n"


NOTES = """**The differences, explained.**

- *Frames and signs (table 1).* With the same Glauert uniform inflow the two codes agree in C_T, C_Q, H and Y
  at every shaft angle and for both cyclic components, with dynbem driven as: flight north in still air,
  R_hub = R_y(-alpha_s), tilt_lon = theta1c, tilt_lat = -theta1s (its azimuth runs from the nose, helicalc's
  from the tail, in the same sense). theta1s = -2 deg lowers C_T from 0.011297 to 0.010504 in both (the advancing
  side is east, +y, in dynbem); theta1c = +2 deg gives C_Y -7.6e-5 in both; H is rearward in both; a forward
  shaft tilt gives dynbem a forward world force. No sign, azimuth or cyclic-convention problem was found in
  helicalc's H, Y or cyclic.
- *Same inflow (tables 2a, 2b).* dynbem's blade-element sweep with helicalc's two momentum inflows reproduces
  helicalc to 0.01 % in C_T up to mu 0.2. What is left (C_T +0.2 %, C_Q -0.8 %, C_H +4 % at mu 0.35) is two
  element rules: dynbem skips the reversed-flow elements, and its linear polar adds C_D = cd0 + (|alpha| -
  alpha_stall) past stall (the inboard retreating elements, at incidences below -11 deg already at mu 0.05,
  which is the +0.15 % in C_H there). helicalc's elements integrated again with those two rules give dynbem's
  loads to 1e-12 %.
- *Reversed flow (table 2c), a suspected helicalc issue.* helicalc's LinearPolar wraps alpha into [-pi, pi)
  and clips a alpha, so at alpha near -180 deg (the reversed-flow circle) it returns C_L = -cl_max; with
  cos(phi) < 0 that is an upward force (c_n up to +1.19 at mu 0.35). A thin aerofoil in reversed flow has
  C_L ~ a (alpha + pi) there, small, and its force is downward (helicalc's bundled NACA 0012 table, trailing
  edge first past 90 deg, gives C_L = +0.375 at alpha = -175 deg, LinearPolar -1.2). The spurious share
  is +0.15 % of C_T, -0.26 % of C_Q and +2.0 % of C_H at mu 0.35, alpha_s 0, growing with mu^2. File: helicalc/airfoil/polar.py,
  LinearPolar.coefficients (the wrap_angle and the +-cl_max clip); analytic sections only.
- *Hover (table 3a, mu = 0 rows of 3b, 3c, 4).* The mu = 0 rows are benchmarks/compare_peer.py's 8-deg row to
  all digits (dynbem 0.005969 / 0.0004895, helicalc matched 0.00581 / 0.00047919: -2.66 %, -2.11 %); with no
  tip loss both give Glauert's hover, 0.0062185. The hover gap is dynbem's: its own element balance solved
  exactly without swirl equals helicalc to 0.00 % at 2, 8 and 12 deg. dynbem's element iteration carries a
  swirl factor a' = 1 / (4 F sin(phi) cos(phi) / (sigma_r c_t) - 1) > 0 added as v_t = Omega r (1 + a') (the
  wind-turbine sign: a helicopter's swirl slows the blade's relative flow), +2.8 % C_T at 8 deg and +4.3 % at
  12 deg; at 2 deg its 60 half-relaxed fixed-point steps oscillate without converging on the inboard third of
  the blade (+17 %): compare_peer.py's unexplained 2-deg row.
- *Quasi-static BEM in forward flight (tables 3b, 3c).* dynbem keeps the axial element balance
  4 F lambda (lambda - lambda_climb) = sigma_r c_n (lambda^2 + x^2) at every azimuth: no mu in the mass flux
  (Glauert's sqrt(mu^2 + lambda^2), helicalc's `annulus`) and the in-plane speed x, not x + mu sin(psi), on the
  blade-element side. Its induced velocity therefore stays at the hover value, and at fixed collective its C_T
  rises only 33 % from hover to mu 0.35 where every helicalc model (and dynbem's own sweep with Glauert's
  inflow, table 2a) rises 125-145 %: helicalc `annulus` is +10 % at mu 0.05 and +59 to +65 % from mu 0.2. The
  exact-root column shows that its swirl term and iteration account for only 2-3 % of this. Its C_Q, with a
  hover-like induced power, is 10-27 % above helicalc's (annulus) from mu 0.2 at alpha_s 0. The
  quasi-static model has no longitudinal inflow gradient, so its Y force is zero by symmetry (not tabulated).
  The helicalc models among themselves: uniform and linear differ from annulus by 2-9 % in C_T, and uniform's C_Q is 14 % lower in
  hover (uniform inflow is the ideal, minimum induced power; the untwisted blade's local inflow is far from
  uniform).
- *dynbem's windmill jump (rows marked *).* For lambda_climb < -0.02 (here alpha_s -5 deg, mu >= 0.25) dynbem
  takes its descent root of the same quadratic: C_T 0.024 (four times hover), negative torque and a forward H,
  a discontinuity at fixed controls (C_T 0.0077 at mu 0.225, 0.0239 at 0.25). The switch sits at
  lambda_climb = -0.020 for shaft angles -3, -5 and -8 deg alike (found by sweeping mu; the published source
  switches at lambda_climb < 0, and its windmill solver is disabled here because v_edge > 1.5 |v_climb|).
  helicalc stays on the helicopter branch, continuous in mu. A dynbem artefact.
- *Pitt-Peters (table 4).* Three things separate dynbem's steady state from helicalc:
  (a) dynbem normalizes the hub moments by rho A Omega R R V_mf and divides the L-matrix targets by mu_T again,
  so its moment feedback is 1/mu_T (5 at mu 0.2) times Pitt and Peters' (the evidence lines above: its state
  satisfies the twice-divided targets to all digits, not the once-divided ones). At mu 0.2, alpha_s 0 its lateral
  harmonic is -0.047 where the once-divided target at the same loads is -0.0095, and its lambda_0 0.0347
  where that target is 0.0257 (the +L_off C_M term). This is one half to two thirds of helicalc's 4.5-21 %
  excess over dynbem's C_T at alpha_s >= 0.
  (b) For any upward free stream through the disc slower than twice the hover induced velocity (alpha_s < 0 at
  every mu here) dynbem replaces lambda_0 by Leishman's axial vortex-ring polynomial, regardless of the
  advance ratio (lambda_0 0.080 at mu 0.3 against Glauert's 0.012), so its C_T stays near hover (helicalc 19-150 %
  above it). The `once` columns drop this override and the double division.
  (c) What remains (`once`: helicalc linear 2.5-11 % higher) is model physics: this untrimmed rigid rotor
  carries a large roll moment (the advancing side's lift), which Pitt-Peters feeds back as more inflow on the
  advancing side (lambda_s < 0 in dynbem's azimuth), while Drees' k_y = -2 mu puts less there (lambda_s =
  +2 mu lambda_0 > 0). The longitudinal harmonic agrees closely (-0.0301 once, -0.0300 Drees, at mu 0.2,
  alpha_s 0). dynbem's larger C_H (2.4 times helicalc's at mu 0.2) is the induced drag of that extra
  advancing-side inflow. (Possibly also: the usual symmetric Pitt-Peters L-matrix gives -L_off C_M in
  lambda_0 in dynbem's sign of C_M, where dynbem has +L_off C_M; kept as dynbem's in `once`.)
- *dynbem.relax_inflow* with its defaults (200 steps of 5 ms) does not settle at mu <= 0.2 here (it diverges
  in hover and at mu 0.05): the harmonic states' loop gain is about 27 there, inflated by (a). The steady
  states here are Newton solutions of dynbem's own derivative."""


if __name__ == "__main__":
    main()
