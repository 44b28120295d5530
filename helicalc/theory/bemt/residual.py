"""The per-element residual in the inflow angle, and the loads at the root.

At an element with inflow angle phi [rad] (of the resultant below the plane
of rotation) the blade-element side gives the incidence alpha = theta - phi,
the section's C_L and C_D at the element's Mach (and Reynolds) number, and
the normal and tangential force coefficients

    C_n = C_L cos(phi) - C_D sin(phi),   C_t = C_L sin(phi) + C_D cos(phi)

(lecture notes eq. 4.4, 4.12-4.13): the blade-element model of
helicalc.theory.elements, shared with forward flight. The inflow model (helicalc.theory.inflow)
puts them into its momentum balance and returns the residual R(phi), zero at
the solution; the loss model gives the factor F it uses. Nothing here knows
which inflow model or which loss model it is given.

The Mach number fed to the polar is V / a with V = U_T / cos(phi), the
resultant without swirl, so that R stays an explicit function of phi; the
swirl changes V by w / (Omega r), below 1% except at the innermost stations,
and the Mach number reported is the one the polar used.
"""

from __future__ import annotations

import numpy as np

from helicalc.theory.bemt.grid import ElementGrid
from helicalc.theory.elements import BladeElements, LossProduct, axial_mach, reads_mach


class ElementProblem:
    """The residual of every element of a grid, for one rotor and one set of options.

    rotor: geometry and polar; grid: ElementGrid; options: BemtOptions (its
    tip_loss, root_loss and inflow are model objects). elements: the blade-element
    model (helicalc.theory.elements.BladeElements, its losses the LossProduct at the
    grid's stations). evaluate(phi, i) gives
    the residual and the element quantities at inflow angles phi [rad] of the
    elements i (flat indices).
    """

    def __init__(self, rotor, grid: ElementGrid, options):
        self.grid = grid
        self.polar = rotor.polar
        self.reynolds = grid.reynolds
        self.blades = rotor.blades
        self.opts = options
        self.inflow = options.inflow
        self.kappa = 2.0 / options.contraction_ratio**2
        self.x0 = rotor.root_cutout_ratio
        self.x = grid.r_over_r
        self.sigma_r = grid.local_solidity
        self.theta = grid.pitch
        self.omega_r = grid.tangential_velocity
        self.vz = grid.normal_velocity
        self.sound = grid.speed_of_sound
        self.lam = grid.inflow_ratio
        # by the inflow ratio the residual sees: a climb rate so small against Omega r that
        # V_z / (Omega r) is zero (a subnormal V_z) is hover, not a descent without through-flow
        self.descent = self.lam < 0
        self.climb = self.lam > 0
        self.any_climb = bool(np.count_nonzero(self.climb))
        self.any_axial_motion = self.any_climb or bool(np.count_nonzero(self.descent))
        if options.root_loss.active and self.x0 <= 0:
            raise ValueError("root loss needs a root cutout > 0")
        # the blade-element model, with the station parts of the loss factors once per solve
        self.losses = LossProduct.of(options.tip_loss, options.root_loss, self.blades, self.x, self.x0)
        self.elements = BladeElements(self.polar, self.losses)
        self._loss, self._sections = self.losses.factor, self.elements.sections  # (bound once: the hot path)
        self.uses_mach = reads_mach(self.polar)
        self.kappa_lam = self.kappa * self.lam  # the inflow model's per-element constants
        self.quarter_sigma_r = 0.25 * self.sigma_r

    def loss(self, abs_s, i):
        """Loss factor F [-] (tip times root) at |sin(phi)| abs_s of elements i, of abs_s's shape."""
        return self._loss(abs_s, i, True)

    def section(self, alpha, mach, i):
        """(C_L, C_D) [-] of elements i at incidence alpha [rad] and Mach number mach [-]."""
        return self.elements.coefficients(alpha, mach, None if self.reynolds is None else self.reynolds[i])

    def evaluate(self, phi, i, loads=True):
        """Residual and the quantities behind it at inflow angles phi [rad] for elements i.

        Returns residual, s = sin(phi), c = cos(phi), f, alpha, mach, cl, cd, cn, ct
        and the inflow model's extra (for the descent stations on the empirical curve: positions in i,
        U_t / (Omega r), whether the curve applies, whether the swirl balance was
        solved; None when no element of i uses it). loads=False: without the quantities only
        the loads need (ct None, and mach None when the polar does not use it).
        """
        s, c = np.sin(phi), np.cos(phi)
        abs_s = np.abs(s)
        f = self._loss(abs_s, i, True)
        mach = None
        if loads or self.uses_mach:  # the polar's Mach number, omega_r / (max(c, 1e-12) sound)
            mach = axial_mach(self.omega_r[i], c, self.sound[i])
        alpha, cl, cd, cn, ct = self._sections(self.theta[i], phi, s, c, mach,
                                               None if self.reynolds is None else self.reynolds[i], None, loads)
        residual, extra = self.inflow.residual(self, i, s, c, abs_s, f, cl, cn)
        return residual, s, c, f, alpha, mach, cl, cd, cn, ct, extra

    def residual(self, phi, i):
        """R(phi) [-] of elements i at inflow angles phi [rad]: evaluate's first value, without
        the quantities only the loads need."""
        return self.evaluate(phi, i, loads=False)[0]


def element_loads(problem: ElementProblem, rotor, phi, s, c, f, cl, cd, cn, ct, extra):
    """Velocities and loads of every element at its root phi [rad] (s, c: its sine and cosine;
    the other quantities ElementProblem.evaluate's there).

    Returns a dict of flat arrays: induced_velocity V_i [m/s] (normal to the
    disc, positive down), swirl_velocity w [m/s], thrust_per_length dT/dr
    [N/m] and torque_per_length dQ/dr [N m/m] of all blades together, with
    regular (the inflow model's swirl balance has a solution) and empirical
    (the element used the empirical vortex-ring curve) flags.
    """
    grid = problem.grid
    u_t, regular, empirical = problem.inflow.tangential_velocity(problem, phi, s, c, f, cl, extra)
    u_a = u_t * np.tan(phi)
    v_r2 = (u_t / c) ** 2
    q_dyn = 0.5 * grid.density * grid.chord * v_r2 * rotor.blades
    return {
        "thrust_per_length": q_dyn * cn,
        "torque_per_length": q_dyn * ct * grid.radius,
        "induced_velocity": u_a - problem.vz,
        "swirl_velocity": problem.omega_r - u_t,
        "regular": regular,
        "empirical": empirical,
    }
