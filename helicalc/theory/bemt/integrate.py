"""Integration over the blade: element loads to rotor totals and coefficients.

Midpoint rule on the equal annuli of helicalc.rotor.discretise (error O(dr^2)
for smooth loading, about O(dr^1.5) with the Prandtl tip factor); the
coefficients in the helicopter convention (README, "Conventions"); the
momentum-theory reference quantities (v_h, ideal power, figure of merit) at
the rotor's own thrust (lecture notes eq. 2.9, 2.13); the flow state of each
point (helicalc.theory.descent).
"""

from __future__ import annotations

import numpy as np

from helicalc.results import RotorPerformance, RotorSolution, SpanwiseDistribution
from helicalc.theory import descent, momentum


def _over_disc(per_element, weight):
    """sum over the stations of per_element * weight, averaged over the azimuths: (points,)
    from (points, azimuths, stations) (one azimuth in axial flight: the plain sum). NaN for
    a point with an unconverged element (its elements are NaN), which the point mask sets
    anyway."""
    per_azimuth = np.add.reduce(per_element * weight, axis=2)  # np.sum's numbers without its wrapper
    return per_azimuth[:, 0] if per_azimuth.shape[1] == 1 else per_azimuth.mean(axis=1)


def _extreme(values, reduce, empty):
    """reduce (np.min or np.max) of each point's finite values over (azimuths, stations); NaN
    for a point with none."""
    out = reduce(np.where(np.isfinite(values), values, empty), axis=(1, 2))  # ndarray.min / .max
    return np.where(np.isfinite(out), out, np.nan)


def integrate(rotor, blade, cond, fields, station_ok, iterations, empirical, multiple_roots) -> RotorSolution:
    """Integrate the stations (midpoint rule), average the azimuths, derive the coefficients.

    rotor, blade: geometry [m]; cond: the operating points (SI); fields: element arrays of
    shape (points, azimuths, stations) (SI, radians); station_ok, empirical, multiple_roots:
    flags of that shape; iterations: root-finder iterations. Returns the RotorSolution (its spanwise
    arrays (points, stations) when there is one azimuth)."""
    converged = station_ok.all(axis=(1, 2))
    every_converged = np.count_nonzero(converged) == converged.size
    # NaN for a point with an unconverged station (x 1.0 elsewhere: the same numbers, so left
    # out where every point converged)
    point_mask = None if every_converged else np.where(converged, 1.0, np.nan)
    dr = blade.width[None, None, :]
    thrust = _over_disc(fields["thrust_per_length"], dr)
    torque = _over_disc(fields["torque_per_length"], dr)
    if point_mask is not None:
        thrust *= point_mask
        torque *= point_mask
    power = torque * cond.omega
    area = rotor.disc_area
    tip_speed = cond.omega * rotor.radius
    rho = cond.density
    dynamic = rho * area * tip_speed**2  # rho pi R^2 (Omega R)^2 [N]
    ct = thrust / dynamic
    cq = torque / (dynamic * rotor.radius)
    cp = power / (rho * area * tip_speed**3)
    sigma = rotor.solidity
    v_h = momentum.hover_induced_velocity(thrust, rho, area)
    p_ideal = momentum.ideal_power(thrust, cond.climb_rate, rho, area, v_h)
    figure_of_merit = np.where(power > 0, p_ideal / power, np.nan)  # (errors ignored by solve)
    power_loading = np.where(power > 0, thrust / power, np.nan)
    annulus_area = 2 * np.pi * blade.radius[None, None, :] * dr
    mean_vi = _over_disc(fields["induced_velocity"], annulus_area) / np.add.reduce(annulus_area, axis=None)
    performance = RotorPerformance(
        thrust=thrust, torque=torque, power=power, ct=ct, cq=cq, cp=cp,
        ct_over_sigma=ct / sigma, figure_of_merit=figure_of_merit,
        mean_induced_velocity=mean_vi if point_mask is None else mean_vi * point_mask, hover_induced_velocity=v_h,
        ideal_power=p_ideal, disc_loading=thrust / area, power_loading=power_loading,
        tip_mach=tip_speed / cond.speed_of_sound, tip_speed=tip_speed,
    )
    axial = station_ok.shape[1] == 1

    def spanwise_shape(a):
        return a[:, 0, :] if axial else a

    distribution = SpanwiseDistribution(
        r_over_r=blade.r_over_r, radius=blade.radius, converged=spanwise_shape(station_ok),
        empirical=spanwise_shape(empirical), multiple_roots=spanwise_shape(multiple_roots), **{k: spanwise_shape(v) for k, v in fields.items()},
    )
    if every_converged:
        failed = ((),) * converged.size
    else:  # one pass over the failed elements, not a Python loop over every point
        point, station = np.nonzero(np.any(~station_ok, axis=1))  # failed at any azimuth
        split = np.split(station, np.cumsum(np.bincount(point, minlength=converged.size))[:-1])
        failed = tuple(tuple(part.tolist()) for part in split)
    state = descent.flow_state(cond.climb_rate, thrust, v_h)
    return RotorSolution(
        conditions=cond, performance=performance, spanwise=distribution, converged=converged,
        failed_stations=failed, flow_state=state, iterations=iterations.max(axis=(1, 2)),
        empirical=empirical.any(axis=(1, 2)), multiple_roots=multiple_roots.any(axis=(1, 2)),
        mach_min=_extreme(fields["mach"], np.minimum.reduce, np.inf),
        mach_max=_extreme(fields["mach"], np.maximum.reduce, -np.inf),
    )
