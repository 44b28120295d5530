"""Inflow models of forward flight, in one registry: the induced flow through the disc.

Each model gives lambda_i(x, psi) [-] (induced velocity / Omega R, positive down
through the disc) for K rotor states. ``uniform`` and ``linear`` carry one
rotor-level unknown, the mean induced inflow lambda_0, closed by Glauert's
momentum equation; ``annulus`` solves a local momentum balance at every
element and has none. Each model says so itself: ``unknowns`` (the names of
its rotor-level unknowns), ``equations`` (theirs) and ``induced`` (lambda_i
and the sections at it).

- uniform: lambda_i = lambda_0 with
  2 lambda_0 sqrt(mu^2 + lambda^2) = C_T, lambda = lambda_c + lambda_0
  (Glauert, ARC R&M 1111, 1926; Johnson, *Helicopter Theory*, eq. 4.2; Leishman
  2006, eq. 2.126). In hover lambda_0 = sqrt(C_T / 2), momentum theory.
- linear: Drees' first-harmonic distribution
  lambda_i = lambda_0 (1 + k_x x cos(psi) + k_y x sin(psi)),
  k_x = (4/3) (1 - cos(chi) - 1.8 mu^2) / sin(chi), k_y = -2 mu, with the wake
  skew angle chi = atan(mu / |lambda|) (Drees, Aircraft Engineering 21, 1949;
  Leishman 2006, Table 3.2) and lambda_0 from Glauert as above. Written as
  k_x = (4/3) (tan(chi/2) - 1.8 mu sqrt(mu^2 + lambda^2)), the same expression
  without the 0/0 of hover, where k_x = k_y = 0 and linear is uniform.
- annulus: at every element the blade-element thrust of the annulus equals the
  momentum thrust of that annulus with Glauert's mass flux,
  sigma_r (u_T^2 + u_P^2) C_n = kappa F lambda_i sqrt(mu^2 + (lambda_c + lambda_i)^2),
  kappa = 2 / k^2 (4 for the classical contraction, dT = 4 pi r rho F v_i U dr),
  F the tip (and root) loss at the element's inflow angle. At mu = 0 this is the
  axial annulus balance of helicalc.theory.inflow without swirl (derived: divide
  the axial residual by cos^2(phi) and multiply by x^2; tested to 1e-9). It has
  neither the axial solver's swirl nor its empirical descent branch: a slow
  descent is flagged by its flow state (helicalc.theory.forward.solve).

Tip loss with uniform and linear inflow multiplies the section lift, at the
wake's mean helix angle phi_w = atan(lambda / x) (the hover form; Johnson 1980,
sec. 4.1.3 uses an effective radius B, which this replaces by Prandtl's factor
so that ``tip_loss = "none"`` and ``"prandtl"`` mean what they mean in hover).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from helicalc.registry import lookup
from helicalc.theory.rootfind import find_roots

MEAN_INFLOW = "lambda_0"  # the name of the rotor-level unknown of uniform and linear inflow

# first-sign-change search of the annulus balance, outward from lambda_i = 0 [-]
_ANNULUS_SAMPLES = np.array([0.002, 0.005, 0.01, 0.02, 0.04, 0.08, 0.16, 0.32, 0.64])


@dataclass(frozen=True)
class UniformInflow:
    """Glauert's uniform inflow (the module docstring)."""

    name: str = "uniform"
    summary: ClassVar[str] = "uniform induced inflow, Glauert's momentum (Glauert 1926)"
    unknowns: ClassVar[tuple[str, ...]] = (MEAN_INFLOW,)

    def distribution(self, elements, lambda_0):
        """lambda_i [-] (K, 1, 1) for lambda_0 [-] (K,)."""
        return np.asarray(lambda_0, dtype=float)[:, None, None]

    def lift_factor(self, elements, lambda_0):
        """The loss factor F [-] on lift at the wake's mean helix angle (K, 1, stations)."""
        lam = elements.lambda_c + np.asarray(lambda_0, dtype=float)[:, None, None]
        return elements.loss_factor(np.abs(lam) / np.hypot(lam, elements.x))

    def induced(self, elements, values: dict, kappa: float):
        """lambda_i [-] (broadcastable to the elements) and the sections there
        (DiscElements.sections, with the lift_factor F [-] of every element) for the
        variables values (MEAN_INFLOW: lambda_0 [-] (K,)); kappa [-] is not used."""
        lambda_0 = values[MEAN_INFLOW]
        lam_i = self.distribution(elements, lambda_0)
        f = self.lift_factor(elements, lambda_0)
        sec = elements.sections(lam_i, lift_factor=f)
        sec["lift_factor"] = np.broadcast_to(f, elements.shape)
        return lam_i, sec

    def equations(self, mu, lambda_c, values: dict, ct) -> list:
        """The model's equations [-] (each (K,), zero when satisfied): Glauert's balance at
        advance ratio mu [-], free-stream inflow lambda_c [-], thrust coefficient ct [-] and
        lambda_0 = values[MEAN_INFLOW] [-]."""
        return [self.momentum_equation(mu, lambda_c, values[MEAN_INFLOW], ct)]

    @staticmethod
    def momentum_equation(mu, lambda_c, lambda_0, ct):
        """Glauert's balance 2 lambda_0 sqrt(mu^2 + lambda^2) - C_T [-] (zero when satisfied)."""
        return 2.0 * lambda_0 * np.hypot(mu, lambda_c + lambda_0) - ct


@dataclass(frozen=True)
class LinearInflow(UniformInflow):
    """Drees' linear inflow (the module docstring)."""

    name: str = "linear"
    summary: ClassVar[str] = "Drees' first-harmonic inflow, Glauert's mean (Drees 1949)"

    @staticmethod
    def gradients(mu, lambda_total):
        """Drees' k_x, k_y [-] for advance ratio mu [-] and inflow ratio lambda [-]. The wake
        skew angle chi = atan(mu / |lambda|) is measured from the wake's axis, whichever way
        the wake leaves the disc (with lambda < 0, a wake blown up through the disc, the
        signed form would put chi past 90 deg and k_x to infinity)."""
        chi = np.arctan2(mu, np.abs(lambda_total))  # wake skew angle from the shaft axis
        k_x = (4.0 / 3.0) * (np.tan(0.5 * chi) - 1.8 * mu * np.hypot(mu, lambda_total))
        return k_x, -2.0 * mu

    def distribution(self, elements, lambda_0):
        lam0 = np.asarray(lambda_0, dtype=float)[:, None, None]
        k_x, k_y = self.gradients(elements.mu, elements.lambda_c + lam0)
        return lam0 * (1.0 + elements.x * (k_x * elements.cos_psi + k_y * elements.sin_psi))


@dataclass(frozen=True)
class AnnulusInflow:
    """Local momentum per annulus and azimuth (the module docstring)."""

    name: str = "annulus"
    summary: ClassVar[str] = "local momentum at every element (Glauert's mass flux per annulus)"
    unknowns: ClassVar[tuple[str, ...]] = ()

    def induced(self, elements, values: dict, kappa: float):
        """lambda_i [-] of every element (NaN where its balance did not converge) and the
        sections there (DiscElements.sections, with the lift_factor F [-]: the loss at the
        element's own inflow angle, applied on the momentum side) for kappa = 2 / k^2 [-];
        values (the rotor variables) are not used."""
        lam_i, ok = self.solve(elements, kappa)
        sec = elements.sections(lam_i)
        sec["lift_factor"] = elements.loss_factor(sec["abs_sin_phi"])
        return np.where(ok, lam_i, np.nan), sec

    def equations(self, mu, lambda_c, values: dict, ct) -> list:
        """No rotor-level equation: every element closes its own balance."""
        return []

    def solve(self, elements, kappa: float, xtol: float = 1e-12):
        """lambda_i [-] of every element (elements' shape) and whether each converged: the
        first sign change of the balance outward from lambda_i = 0 (the side the
        element's thrust at lambda_i = 0 points to), closed by the bracketed root finder."""
        shape = elements.shape
        n = int(np.prod(shape))
        sigma = np.ascontiguousarray(np.broadcast_to(elements.sigma_r, shape)).ravel()
        mu = np.ascontiguousarray(np.broadcast_to(elements.mu, shape)).ravel()
        lam_c = np.ascontiguousarray(np.broadcast_to(elements.lambda_c, shape)).ravel()
        losses = elements.losses.spread(shape)

        def balance(lam, index):
            sec = elements.sections(lam, index=index)
            f = losses.factor(sec["abs_sin_phi"], index)
            return sigma[index] * sec["speed2"] * sec["cnz"] - kappa * f * lam * np.hypot(mu[index], lam_c[index] + lam)

        everything = np.arange(n)
        g0 = balance(np.zeros(n), everything)
        direction = np.where(g0 >= 0, 1.0, -1.0)
        lower = np.zeros(n)
        g_lower = g0.copy()
        upper = np.full(n, np.nan)
        g_upper = np.full(n, np.nan)
        open_ = np.isfinite(g0) & (g0 != 0)
        for sample in _ANNULUS_SAMPLES:
            idx = np.flatnonzero(open_)
            if idx.size == 0:
                break
            lam = direction[idx] * sample
            g = balance(lam, idx)
            change = np.sign(g) != np.sign(g_lower[idx])
            hit = idx[change & np.isfinite(g)]
            upper[hit], g_upper[hit] = lam[change & np.isfinite(g)], g[change & np.isfinite(g)]
            miss = idx[~change & np.isfinite(g)]
            lower[miss], g_lower[miss] = lam[~change & np.isfinite(g)], g[~change & np.isfinite(g)]
            open_[idx[change | ~np.isfinite(g)]] = False
        lam_out = np.where(g0 == 0, 0.0, np.nan)
        ok = g0 == 0
        found = np.isfinite(upper)
        if found.any():
            idx = np.flatnonzero(found)
            roots = find_roots(lambda x, i: balance(x, idx[i]), lower[idx], upper[idx], g_lower[idx],
                               g_upper[idx], xtol=xtol)
            lam_out[idx] = roots.x
            ok[idx] = roots.converged
        return lam_out.reshape(shape), ok.reshape(shape)


FORWARD_INFLOW_MODELS = {model.name: model for model in (UniformInflow(), LinearInflow(), AnnulusInflow())}
"""Forward-flight inflow models by name (the file key solver.forward_inflow, --inflow)."""

DEFAULT_FORWARD_INFLOW = "uniform"


def forward_inflow_model(model):
    """The forward-flight inflow model object for a name (or the object itself); ValueError
    naming the choices."""
    return lookup(FORWARD_INFLOW_MODELS, "forward-flight inflow model", model)
