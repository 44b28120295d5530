"""The element grid: every blade element of every operating point, flattened.

The grid has the shape (points, azimuths, stations). An element is one blade
station at one azimuth of one operating point; the solver treats every element
as an independent root problem in its inflow angle, so the whole grid is one
array problem. Axial flight (hover, climb, descent) is axisymmetric and has one
azimuth; forward flight adds azimuths (psi [rad], zero over the tail, blade
advancing at pi/2) and its own free-stream components, and nothing else here
changes: the residual, the root solve and the integration see flat arrays.

Element arrays are flattened in C order (point, then azimuth, then station).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from helicalc.results import OperatingConditions
from helicalc.rotor import REFERENCE_STATION, BladeStations
from helicalc.theory.elements import section_reynolds


@dataclass(frozen=True)
class ElementGrid:
    """Per-element parameters of the blade-element problem, flat arrays of size prod(shape).

    shape: (points, azimuths, stations); azimuth psi [rad]; r_over_r x [-];
    radius r [m]; chord c [m]; local_solidity sigma_r = b c / (2 pi r) [-];
    pitch theta [rad] (collective plus built-in twist); tangential_velocity
    U_T, the free-stream velocity in the plane of rotation at the element,
    Omega r in axial flight [m/s]; normal_velocity, the free-stream velocity
    through the disc, positive up (V_z in axial flight) [m/s]; inflow_ratio
    lam = normal / tangential [-]; density [kg/m^3]; speed_of_sound [m/s];
    reynolds: the section Reynolds number rho sqrt(U_T^2 + U_P^2) c / mu [-]
    of the free stream at the element (no induced flow), or None when the
    polar does not use it.
    """

    shape: tuple[int, int, int]
    azimuth: np.ndarray
    r_over_r: np.ndarray
    radius: np.ndarray
    chord: np.ndarray
    local_solidity: np.ndarray
    pitch: np.ndarray
    tangential_velocity: np.ndarray
    normal_velocity: np.ndarray
    inflow_ratio: np.ndarray
    density: np.ndarray
    speed_of_sound: np.ndarray
    reynolds: np.ndarray | None

    @property
    def size(self) -> int:
        return math.prod(self.shape)


def reference_reynolds(rotor, density, omega, climb_rate, speed_of_sound) -> np.ndarray:
    """Section Reynolds number [-] at the reference station 0.75 R of operating points with
    density [kg/m^3], omega [rad/s], climb_rate [m/s], speed_of_sound [m/s] (arrays or
    scalars): the chord there, the resultant of 0.75 Omega R and V_z, the point's air."""
    x = REFERENCE_STATION
    chord = float(rotor.chord_at(x))
    return np.atleast_1d(section_reynolds(density, x * np.asarray(omega) * rotor.radius, climb_rate, chord,
                                          speed_of_sound))


def axial_grid(blade: BladeStations, conditions: OperatingConditions, with_reynolds: bool = False) -> ElementGrid:
    """The element grid of axial flight: one azimuth, U_T = Omega r, U_P = V_z.

    blade: the stations [m, rad]; conditions: operating points (SI);
    with_reynolds: compute each element's section Reynolds number (for polars
    tabulated at several Reynolds numbers), with mu from Sutherland's law at
    the temperature of the speed of sound.
    """
    n_pts, n_st = conditions.size, blade.r_over_r.size

    def per_station(a):  # the station values repeated for every point
        return a if n_pts == 1 else np.tile(a, n_pts)

    def per_point(a):  # each point's value repeated for every station
        return np.repeat(a, n_st)

    omega_r = np.multiply.outer(conditions.omega, blade.radius).ravel()
    vz = per_point(conditions.climb_rate)
    density = per_point(conditions.density)
    sound = per_point(conditions.speed_of_sound)
    chord = per_station(blade.chord)
    reynolds = None
    if with_reynolds:
        reynolds = section_reynolds(density, omega_r, vz, chord, sound)
    return ElementGrid(
        shape=(n_pts, 1, n_st),
        azimuth=np.zeros(n_pts * n_st),
        r_over_r=per_station(blade.r_over_r),
        radius=per_station(blade.radius),
        chord=chord,
        local_solidity=per_station(blade.local_solidity),
        pitch=np.add.outer(conditions.collective, blade.pitch_offset).ravel(),
        tangential_velocity=omega_r,
        normal_velocity=vz,
        inflow_ratio=vz / omega_r,
        density=density,
        speed_of_sound=sound,
        reynolds=reynolds,
    )


def grid_subset(grid: ElementGrid, elements) -> ElementGrid:
    """The elements of grid at flat indices elements, as a grid of shape (1, 1, count): the
    same per-element parameters (each element is an independent root problem, so a subset
    solves to the same numbers)."""
    values = {name: (value[elements] if isinstance(value, np.ndarray) else value)
              for name, value in vars(grid).items()}
    values["shape"] = (1, 1, int(np.size(elements)))
    return ElementGrid(**values)


def grids_joined(grids) -> ElementGrid:
    """Several grids' elements one after another, as a grid of shape (1, 1, total count)."""
    first = grids[0]
    values = {name: (np.concatenate([getattr(g, name) for g in grids]) if isinstance(value, np.ndarray) else value)
              for name, value in vars(first).items()}
    values["shape"] = (1, 1, sum(g.size for g in grids))
    return ElementGrid(**values)
