"""The blade-element model of both solvers: angles, Mach and Reynolds numbers, section loads, losses.

One element is one blade station at one azimuth of one operating point. With
the velocities at the element in the plane of rotation U_T and through the disc
U_P (positive down through it), the inflow angle is phi = atan2(U_P, U_T)
[rad], below the plane of rotation, and the section sees (lecture notes eq.
4.4, 4.12-4.13; Johnson, *Helicopter Theory*, 1980, sec. 5.2; Leishman,
*Principles of Helicopter Aerodynamics*, 2nd ed. 2006, sec. 3.2):

    alpha = theta - phi                        incidence [rad], theta the pitch
    M = U / a,  U = sqrt(U_T^2 + U_P^2)        Mach number [-], a the speed of sound
    C_L, C_D = polar(alpha, M[, Re])           the section's coefficients [-]
    C_n = C_L cos(phi) - C_D sin(phi)          normal to the disc [-]
    C_t = C_L sin(phi) + C_D cos(phi)          in the disc, against the rotation [-]

and the loss factor F = F_tip(|sin phi|) F_root(|sin phi|) [-] of the loss
models (helicalc.theory.losses; the tip and root factors multiplied, Ning
2014). The axial solver (helicalc.theory.bemt.residual) takes phi as its
unknown and knows U_T, so its resultant is U_T / cos(phi) (axial_mach); the
forward-flight disc (helicalc.theory.forward.disc) knows U_T and U_P, so it
takes phi from them and the resultant from both (resultant_mach), and its
reversed-flow region (U_T < 0) needs the incidence wrapped to [-pi, pi). The
Reynolds number is the free stream's at the element, without the induced flow
(section_reynolds). Everything is elementwise on numpy arrays of any one
shape: the solvers pass the arrays they hold, and nothing here copies them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from helicalc.airfoil.compressibility import compressibility_model
from helicalc.airfoil.polar import wrap_angle
from helicalc.airfoil.reynolds import reynolds_number
from helicalc.atmosphere import GAS_CONSTANT_AIR, HEAT_CAPACITY_RATIO

_COS_FLOOR = 1e-12  # [-] cos(phi) floor of axial_mach: finite at phi = +-pi/2


def inflow_angle(tangential_velocity, normal_velocity):
    """phi = atan2(U_P, U_T) [rad] from the velocities in the plane of rotation U_T and down
    through the disc U_P (any one unit: [m/s] or divided by Omega R [-]); exact, reversed
    flow (U_T < 0) included."""
    return np.arctan2(normal_velocity, tangential_velocity)


def axial_mach(tangential_velocity, cos_phi, speed_of_sound):
    """M = U_T / (max(cos(phi), 1e-12) a) [-]: the Mach number of the resultant U_T / cos(phi)
    from the in-plane velocity U_T [m/s], cos(phi) [-] and the speed of sound a [m/s] (the
    axial solver's, phi its unknown; computed in one fresh array)."""
    mach = np.maximum(cos_phi, _COS_FLOOR)
    mach *= speed_of_sound
    np.divide(tangential_velocity, mach, out=mach)
    return mach


def resultant_mach(speed2, tip_speed, speed_of_sound):
    """M = sqrt(u_T^2 + u_P^2) Omega R / a [-] from speed2 = u_T^2 + u_P^2 [-] (the velocities
    divided by the tip speed), the tip speed Omega R [m/s] and the speed of sound a [m/s]."""
    return np.sqrt(speed2) * tip_speed / speed_of_sound


def temperature_of(speed_of_sound):
    """Static temperature T = a^2 / (gamma R) [K] from the speed of sound a [m/s] (ideal gas)."""
    return np.asarray(speed_of_sound, dtype=float) ** 2 / (HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR)


def section_reynolds(density, tangential_velocity, normal_velocity, chord, speed_of_sound):
    """Section Reynolds number rho sqrt(U_T^2 + U_P^2) c / mu [-] of the free stream at an
    element (no induced flow): density [kg/m^3], velocities [m/s], chord [m], speed of
    sound [m/s] (mu from Sutherland's law at its temperature)."""
    speed = np.hypot(tangential_velocity, normal_velocity)
    return reynolds_number(density, speed, chord, temperature_of(speed_of_sound))


def reads_mach(polar) -> bool:
    """Whether the polar's C_L or C_D depends on the Mach number: a compressibility rule that
    does something (helicalc.airfoil.compressibility, its ``active``), or a table at several
    Mach numbers."""
    if compressibility_model(getattr(polar, "compressibility", "none")).active:
        return True
    mach = getattr(polar, "mach", None)
    return mach is not None and np.size(mach) > 1


@dataclass(frozen=True)
class LossProduct:
    """The loss factor F = F_tip F_root [-] of the tip and root loss models (helicalc.theory.losses)
    at a set of blade stations: each model's station constant (None where it has none or is
    inactive) computed once, the factor at the inflow angle on demand.

    tip, root: loss model objects; tip_constant, root_constant: their station constants [-],
    of the stations' shape (LossProduct.of).
    """

    tip: object
    root: object
    tip_constant: np.ndarray | None
    root_constant: np.ndarray | None

    @classmethod
    def of(cls, tip, root, blades, r_over_r, root_cutout_ratio) -> LossProduct:
        """The product of loss models tip and root for b = blades at stations x = r/R [-] (any
        shape) with root cutout x0 = R0/R [-]; the root constant only when the root model is
        active (an inactive one gives F = 1 whatever x0 is)."""
        return cls(tip, root, tip.tip_constant(blades, r_over_r),
                   root.root_constant(blades, r_over_r, root_cutout_ratio) if root.active else None)

    def spread(self, shape) -> LossProduct:
        """The same product with its constants broadcast to shape and flattened (C order): for
        elements addressed by flat indices."""
        def flat(constant):
            return None if constant is None else np.ascontiguousarray(np.broadcast_to(constant, shape)).ravel()

        return LossProduct(self.tip, self.root, flat(self.tip_constant), flat(self.root_constant))

    def factor(self, abs_sin_phi, at=None, full=False):
        """F [-] at |sin(phi)| abs_sin_phi [-] (the stations' shape, or broadcastable to it), or of
        the stations at (an index of the constants) only: the tip factor times the root factor.
        A float 1.0 when neither model has a station constant, unless full: then always an
        array of abs_sin_phi's shape (a read-only view where F is one number)."""
        tip = self.tip_constant
        if tip is not None and at is not None:
            tip = tip[at]
        f = self.tip.factor(tip, abs_sin_phi)
        root = self.root_constant
        if root is not None:
            f = f * self.root.factor(root if at is None else root[at], abs_sin_phi)
        if full and not (type(f) is np.ndarray and f.ndim):  # (np.ndim's answer without its wrapper)
            return np.broadcast_to(f, np.shape(abs_sin_phi))
        return f


@dataclass(frozen=True)
class BladeElements:
    """The blade-element model (the module docstring): a section polar, the loss product and
    whether the flow may reverse at an element (the incidence then wrapped to [-pi, pi)).

    polar: the section (C_L, C_D from coefficients(alpha, mach[, reynolds])); losses:
    LossProduct; reversed_flow: wrap the incidence (forward flight).
    """

    polar: object
    losses: LossProduct
    reversed_flow: bool = False

    def coefficients(self, alpha, mach, reynolds=None):
        """(C_L, C_D) [-] of the section at incidence alpha [rad], Mach number mach [-] and
        Reynolds number reynolds [-] (None: the polar's own)."""
        if reynolds is None:
            return self.polar.coefficients(alpha, mach)
        return self.polar.coefficients(alpha, mach, reynolds)

    def sections(self, theta, phi, s, c, mach, reynolds=None, lift_factor=None, tangential=True):
        """alpha, C_L, C_D, C_n, C_t of elements with pitch theta [rad] at inflow angle phi [rad]
        (s = sin(phi), c = cos(phi) [-]), Mach number mach [-] and Reynolds number reynolds
        [-] (None: the polar has one); lift_factor [-]: a factor on C_L (None: 1, the
        loss at the element's own inflow angle then belongs to the momentum side); without
        tangential, C_t is None."""
        alpha = theta - phi
        if self.reversed_flow:
            alpha = wrap_angle(alpha)
        if reynolds is None:  # (coefficients(), without its call on the solvers' hot path)
            cl, cd = self.polar.coefficients(alpha, mach)
        else:
            cl, cd = self.polar.coefficients(alpha, mach, reynolds)
        if lift_factor is not None:
            cl = cl * lift_factor
        cn = cl * c  # cl c - cd s and cl s + cd c, in place
        cn -= cd * s
        ct = None
        if tangential:
            ct = cl * s
            ct += cd * c
        return alpha, cl, cd, cn, ct

    def loss(self, abs_sin_phi, at=None):
        """Loss factor F [-] at |sin(phi)| abs_sin_phi [-] (LossProduct.factor)."""
        return self.losses.factor(abs_sin_phi, at)
