"""Gravitation as a vector field in Earth-fixed axes, for round- and flat-Earth equations of motion.

Protocol (:class:`VectorGravity`)
---------------------------------
``gravity.gravitation(r_ecef) -> (..., 3)``: the gravitational acceleration
[m/s^2] (attraction of the Earth's mass only, *no* centrifugal term) at the
Earth-fixed positions ``r_ecef`` (..., 3) [m], in the same Earth-fixed axes.
The rotating-Earth equations of motion (:mod:`phugoid.core.eom_rotating`) are
written in an inertial frame, so the centrifugal and Coriolis accelerations
appear through the kinematics, not here. "Gravity" in the geodetic sense
(gravitation plus centrifugal, what a plumb line feels) is
:func:`apparent_gravity`.

Models
------
* :class:`InverseSquareGravity` -- point mass, ``g = -mu r / |r|^3``.
* :class:`J2Gravity` -- point mass plus the Earth's oblateness term ``J2``
  (the gradient of ``U = mu/r [1 - J2 (a/r)^2 (3 sin^2(phi_c) - 1)/2]``,
  ``phi_c`` geocentric latitude), as in the NESC check cases
  (NASA/TM-2015-218675, "J2" gravitation).
* :class:`FlatEarthGravity` -- wraps a flat-Earth gravity magnitude model of
  :mod:`phugoid.core.gravity` (``g(altitude)``, along +down) for
  :class:`phugoid.core.earth.FlatEarth`, whose Earth-fixed axes are NED.

WGS-84 constants: ``GM = 3.986004418e14 m^3/s^2``, ``a = 6 378 137 m`` and the
normalised second-degree zonal coefficient ``C20 = -0.484166774985e-3``
(NIMA TR8350.2, *Department of Defense World Geodetic System 1984*, 3rd ed.
Amendment 1, 2000, ch. 3 and 5 -- reference [2] of the NESC sheet), i.e.
``J2 = -sqrt(5) C20 = 1.082629821313e-3``; the NESC sheet rounds it to
1.08262982e-3 and its reference trajectories use this value (SIM 05 reports a
local gravitation of 32.10653595191867 ft/s^2 at 30 000 ft on the equator,
reproduced to 1e-15 by this J2 and to 8e-9 ft/s^2 only by the older
``1.08262998905e-3``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from ..constants import WGS84_A, WGS84_C20, WGS84_GM, WGS84_J2
from ..errors import InputError, check_finite
from .earth import as_vectors3  # the shared (..., 3) array check
from .gravity import ConstantGravity

__all__ = [
    "FlatEarthGravity",
    "InverseSquareGravity",
    "J2Gravity",
    "VectorGravity",
    "WGS84_C20",
    "WGS84_J2",
    "apparent_gravity",
]


def _radius(r: np.ndarray, model: str) -> np.ndarray:
    rr = np.sqrt(np.sum(r * r, axis=-1))
    if np.any(rr == 0.0):
        raise InputError(f"{model}: the gravitation of a point mass is undefined at the Earth's centre "
                         "(r_ecef = [0, 0, 0]); pass positions away from the centre")
    return rr


@runtime_checkable
class VectorGravity(Protocol):
    """``gravitation(r_ecef (..., 3) [m]) -> (..., 3) [m/s^2]`` in the same Earth-fixed axes."""

    def gravitation(self, r_ecef) -> np.ndarray:
        ...


@dataclass(frozen=True)
class InverseSquareGravity:
    """Point-mass gravitation ``g = -mu r / |r|^3`` [m/s^2]; ``mu`` [m^3/s^2] (default WGS-84 GM)."""

    mu: float = WGS84_GM

    def __post_init__(self):
        object.__setattr__(self, "mu", check_finite("gravity mu", self.mu, positive=True,
                                                    fix="Give GM in m^3/s^2 (WGS-84: 3.986004418e14)."))

    def gravitation(self, r_ecef) -> np.ndarray:
        r = as_vectors3("r_ecef", r_ecef)
        rr = _radius(r, "InverseSquareGravity")
        return -self.mu * r / (rr**3)[..., None]


@dataclass(frozen=True)
class J2Gravity:
    """Point mass plus oblateness: the gradient of the J2 potential [m/s^2].

    With ``rho = (a/r)^2`` and ``s = z/r`` (sine of the geocentric latitude)::

        g_x = -mu x / r^3 [1 + 1.5 J2 rho (1 - 5 s^2)]
        g_y = -mu y / r^3 [1 + 1.5 J2 rho (1 - 5 s^2)]
        g_z = -mu z / r^3 [1 + 1.5 J2 rho (3 - 5 s^2)]

    (the J2 zonal term of the geopotential, e.g. Vallado, *Fundamentals of
    Astrodynamics and Applications*, ch. 8; Stevens, Lewis & Johnson, *Aircraft
    Control and Simulation*, 3rd ed., sec. 1.4). ``mu`` [m^3/s^2],
    ``radius`` ``a`` [m] and ``j2`` [-] default to WGS-84 (:data:`WGS84_J2`).
    """

    mu: float = WGS84_GM
    radius: float = WGS84_A
    j2: float = WGS84_J2

    def __post_init__(self):
        object.__setattr__(self, "mu", check_finite("gravity mu", self.mu, positive=True))
        object.__setattr__(self, "radius", check_finite("gravity radius", self.radius, positive=True))
        object.__setattr__(self, "j2", check_finite("gravity j2", self.j2))

    def gravitation(self, r_ecef) -> np.ndarray:
        r = as_vectors3("r_ecef", r_ecef)
        r2 = np.sum(r * r, axis=-1)
        if np.any(r2 == 0.0):
            _radius(r, "J2Gravity")
        rr = np.sqrt(r2)
        k = 1.5 * self.j2 * self.radius**2 / r2
        s2 = r[..., 2] ** 2 / r2
        mr3 = -self.mu / (r2 * rr)
        f_xy = mr3 * (1.0 + k * (1.0 - 5.0 * s2))
        f_z = mr3 * (1.0 + k * (3.0 - 5.0 * s2))
        return r * np.stack([f_xy, f_xy, f_z], axis=-1)


@dataclass(frozen=True)
class FlatEarthGravity:
    """Gravity ``[0, 0, g(h)]`` for a flat Earth whose Earth-fixed axes are NED.

    ``model`` is a :mod:`phugoid.core.gravity` model, ``g(altitude [m]) -> [m/s^2]``
    along +down (default :class:`~phugoid.core.gravity.ConstantGravity`); the
    altitude is ``-r_ecef[..., 2]`` (:class:`phugoid.core.earth.FlatEarth`).
    """

    model: object = ConstantGravity()

    def gravitation(self, r_ecef) -> np.ndarray:
        r = as_vectors3("r_ecef", r_ecef)
        g = np.asarray(self.model(-r[..., 2]), dtype=float)
        out = np.zeros(r.shape)
        out[..., 2] = g
        return out


def apparent_gravity(gravity: VectorGravity, r_ecef, rotation_rate: float) -> np.ndarray:
    """Gravity felt at rest on the rotating Earth: gravitation minus the centripetal term [m/s^2].

    ``g_app = g - omega x (omega x r)`` with ``omega = [0, 0, rotation_rate]``
    [rad/s] about ECEF z; ``r_ecef`` (..., 3) [m].
    """
    r = as_vectors3("r_ecef", r_ecef)
    w2 = rotation_rate * rotation_rate
    centrifugal = np.zeros(r.shape)
    centrifugal[..., 0] = w2 * r[..., 0]
    centrifugal[..., 1] = w2 * r[..., 1]
    return gravity.gravitation(r) + centrifugal
