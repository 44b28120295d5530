"""Tip and root loss models: small objects in one registry.

A loss model gives the factor F [-] by which the momentum side of an annulus
balance is multiplied near the blade tip (and, as a root loss, near the root
cutout): the finite number of blades sheds the circulation in discrete
vortices, so the mean induced flow over an annulus is larger than the flow at
the blade. helicalc multiplies the tip and root factors (Ning 2014).

To add a model: one frozen dataclass here with ``name``, ``summary``, ``active``
(whether F can differ from 1: a root loss needs a root cutout then), ``tip``
and ``root`` (the factor itself) and ``tip_constant`` / ``root_constant`` with
``factor`` (the same factor split into what depends on the station only, computed
once per solve, and what depends on the inflow angle: the signatures of
:class:`PrandtlLoss`), and one line in ``LOSS_MODELS``;
the file keys ``solver.tip_loss`` / ``solver.root_loss``, the CLI choices and
the docs' list are generated from the registry.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from helicalc.registry import lookup

_TINY_SIN = 1e-300  # [-] |sin(phi)| floor: the exponent stays finite at phi = 0 (F -> 1 there)
_TWO_OVER_PI = 2.0 / np.pi


@dataclass(frozen=True)
class NoLoss:
    """No tip or root loss: F = 1."""

    name: str = "none"
    summary: ClassVar[str] = "F = 1"
    active: ClassVar[bool] = False  # F = 1 everywhere: nothing to compute

    def tip(self, blades, r_over_r, abs_sin_phi):
        """F = 1 [-]."""
        return 1.0

    def root(self, blades, r_over_r, root_cutout_ratio, abs_sin_phi):
        """F = 1 [-]."""
        return 1.0

    def tip_constant(self, blades, r_over_r):
        """No station constant: None."""
        return None

    def root_constant(self, blades, r_over_r, root_cutout_ratio):
        """No station constant: None."""
        return None

    def factor(self, constant, abs_sin_phi):
        """F = 1 [-]."""
        return 1.0


@dataclass(frozen=True)
class PrandtlLoss:
    """Prandtl's loss factor in Glauert's sin(phi) form.

    Tip: F = (2/pi) arccos(exp(-(b/2)(1 - x)/(x |sin phi|))); root:
    F = (2/pi) arccos(exp(-(b/2)(x - x0)/(x0 |sin phi|))), for b blades at
    x = r/R [-] with root cutout x0 = R0/R [-] and inflow angle phi [rad].
    Prandtl, appendix to A. Betz, "Schraubenpropeller mit geringstem
    Energieverlust", Goettinger Nachrichten (1919); the sin(phi) form of
    H. Glauert, in Durand, *Aerodynamic Theory* IV, div. L (1935), as used by
    A. Ning, *Wind Energy* 17 (2014) 1327-1345, eq. 19-20.
    """

    name: str = "prandtl"
    summary: ClassVar[str] = "Prandtl's factor, Glauert's sin(phi) form (Prandtl 1919, Glauert 1935)"
    active: ClassVar[bool] = True

    def tip(self, blades, r_over_r, abs_sin_phi):
        """Tip factor F [-] at x = r/R [-] with |sin(phi)| [-] (factor of tip_constant)."""
        return self.factor(self.tip_constant(blades, r_over_r), abs_sin_phi)

    def root(self, blades, r_over_r, root_cutout_ratio, abs_sin_phi):
        """Root factor F [-] at x = r/R [-], root cutout x0 = R0/R [-], with |sin(phi)| [-]
        (factor of root_constant)."""
        return self.factor(self.root_constant(blades, r_over_r, root_cutout_ratio), abs_sin_phi)

    def tip_constant(self, blades, r_over_r):
        """The station part g = max((b/2)(1 - x)/x, 0) [-] of the tip exponent g / |sin(phi)|."""
        return np.maximum(0.5 * blades * (1.0 - r_over_r) / r_over_r, 0.0)

    def root_constant(self, blades, r_over_r, root_cutout_ratio):
        """The station part g = max((b/2)(x - x0)/x0, 0) [-] of the root exponent g / |sin(phi)|."""
        return np.maximum(0.5 * blades * (r_over_r - root_cutout_ratio) / root_cutout_ratio, 0.0)

    def factor(self, constant, abs_sin_phi):
        """F = (2/pi) arccos(exp(-g / |sin(phi)|)) [-] from a station constant g [-] (tip_constant
        or root_constant) and |sin(phi)| [-]."""
        ratio = constant / np.maximum(abs_sin_phi, _TINY_SIN)  # g / |sin(phi)|
        if not isinstance(ratio, np.ndarray):  # scalars
            return _TWO_OVER_PI * np.arccos(np.exp(-ratio))
        # in place on the fresh array: the same numbers without the temporaries (-(g / s) is (-g) / s
        # exactly)
        np.negative(ratio, out=ratio)
        np.exp(ratio, out=ratio)
        np.arccos(ratio, out=ratio)
        ratio *= _TWO_OVER_PI
        return ratio


LOSS_MODELS = {model.name: model for model in (PrandtlLoss(), NoLoss())}
"""Tip/root loss models by name (the file key solver.tip_loss / solver.root_loss)."""


def loss_model(model) -> PrandtlLoss | NoLoss:
    """The loss model object for a name (or the object itself); ValueError naming the choices."""
    return lookup(LOSS_MODELS, "loss model", model)


def prandtl_factor(blades, r_over_r, inflow_angle, root_cutout_ratio=None):
    """Prandtl loss factor F [-] at x = r/R [-], phi [rad]: the tip factor, or with
    root_cutout_ratio x0 [-] given the root factor (PrandtlLoss)."""
    abs_s = np.abs(np.sin(inflow_angle))
    if root_cutout_ratio is None:
        return PrandtlLoss().tip(blades, r_over_r, abs_s)
    return PrandtlLoss().root(blades, r_over_r, root_cutout_ratio, abs_s)
