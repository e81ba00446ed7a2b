"""Earth models: shape, rotation, geodetic ⇄ ECEF ⇄ NED, and winds near the Earth.

Frames (right-handed, SI units, angles [rad])
---------------------------------------------
* **ECI** (i): inertial, origin at the Earth's centre, z along the spin axis
  (north), x through the prime meridian at ``t = 0`` (Earth rotation angle zero
  at ``t = 0``, as in the NESC check cases, NASA/TM-2015-218675 sheet row 15).
* **ECEF** (e): turns with the Earth about z at ``rotation_rate``;
  ``C_ei(t) = R3(omega t)`` maps ECI components to ECEF components
  (:func:`dcm_ecef_from_eci`).
* **NED** (n): local north-east-down at the vehicle's *geodetic* latitude and
  longitude (down along the ellipsoid normal); ``C_ne`` maps ECEF components
  to NED components (:meth:`EllipsoidalEarth.dcm_ned_from_ecef`).

Earth models (one interface, :class:`EarthModel`)
-------------------------------------------------
* :class:`WGS84Earth` -- WGS-84 ellipsoid (NIMA TR8350.2, 3rd ed., ch. 3),
  rotating by default.
* :class:`SphericalEarth` -- a sphere, rotating or not.
* :class:`EllipsoidalEarth` -- any oblate ellipsoid; the two above are special
  cases of it.
* :class:`FlatEarth` -- the textbook flat, non-rotating Earth: its "ECEF"
  position is the NED position from a fixed origin on the surface, its NED axes
  are the same everywhere (``C_ne = I``) and latitude/longitude are only a
  small-angle label of that position. With it (and uniform gravity) the
  rotating-Earth equations of motion reduce exactly to the flat-Earth ones.

Every function is vectorised: angles and heights broadcast, vectors are
``(..., 3)``, matrices ``(..., 3, 3)``. Gravity models for these Earths are in
:mod:`phugoid.core.gravity_models`, winds in :mod:`phugoid.core.wind`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from ..constants import WGS84_A, WGS84_F, WGS84_OMEGA
from ..errors import InputError

__all__ = [
    "EarthModel",
    "EllipsoidalEarth",
    "FlatEarth",
    "SphericalEarth",
    "WGS84Earth",
    "dcm_ecef_from_eci",
    "earth_rotation_angle",
]


def as_vectors3(name: str, x) -> np.ndarray:
    """``x`` as a float array of shape (..., 3); an InputError naming ``name`` otherwise."""
    a = np.asarray(x, dtype=float)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise InputError(f"{name} must have shape (..., 3), got shape {a.shape}; "
                         "put the x, y, z components on the last axis")
    return a


def _stack3x3(rows) -> np.ndarray:
    flat = np.broadcast_arrays(*[e for row in rows for e in row])
    return np.stack(flat, axis=-1).reshape(flat[0].shape + (3, 3))


# --------------------------------------------------------------------------- rotation
def earth_rotation_angle(t, rotation_rate: float) -> np.ndarray:
    """Angle [rad] turned by the ECEF frame relative to ECI after ``t`` [s] (zero at t = 0)."""
    return rotation_rate * np.asarray(t, dtype=float)


def dcm_ecef_from_eci(angle) -> np.ndarray:
    """``C_ei = R3(angle)`` (..., 3, 3): ECI components -> ECEF components.

    ``angle`` [rad] is the Earth rotation angle, e.g. ``omega * t``;
    ``C_ei = [[cos, sin, 0], [-sin, cos, 0], [0, 0, 1]]``.
    """
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    if a.ndim == 0:  # the common case in a time-stepping loop: skip the broadcasting machinery
        return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    zero, one = np.zeros_like(a), np.ones_like(a)
    return _stack3x3([[c, s, zero], [-s, c, zero], [zero, zero, one]])


def _dcm_ned_from_ecef(lat, lon) -> np.ndarray:
    """``C_ne`` for geodetic latitude/longitude [rad]: rows are the N, E, D unit vectors in ECEF."""
    lat = np.asarray(lat, dtype=float)
    lon = np.asarray(lon, dtype=float)
    sf, cf = np.sin(lat), np.cos(lat)
    sl, cl = np.sin(lon), np.cos(lon)
    if lat.ndim == 0 and lon.ndim == 0:
        return np.array([[-sf * cl, -sf * sl, cf], [-sl, cl, 0.0], [-cf * cl, -cf * sl, -sf]])
    return _stack3x3([
        [-sf * cl, -sf * sl, cf],
        [-sl, cl, np.zeros_like(sf * sl)],
        [-cf * cl, -cf * sl, -sf],
    ])


# --------------------------------------------------------------------------- protocol
@runtime_checkable
class EarthModel(Protocol):
    """What the equations of motion need from an Earth model.

    ``rotation_rate`` [rad/s] is the spin of ECEF relative to ECI about z (0 for
    a non-rotating Earth); the three methods convert between geodetic
    coordinates (latitude, longitude [rad], height above the surface [m]),
    ECEF position [m] and the NED axes.
    """

    rotation_rate: float

    def ecef_from_geodetic(self, latitude, longitude, height) -> np.ndarray:
        """ECEF position (..., 3) [m]."""
        ...

    def geodetic_from_ecef(self, r_ecef) -> tuple:
        """``(latitude, longitude, height)`` [rad, rad, m]."""
        ...

    def dcm_ned_from_ecef(self, latitude, longitude) -> np.ndarray:
        """``C_ne`` (..., 3, 3): ECEF components -> NED components."""
        ...


# --------------------------------------------------------------------------- ellipsoid
@dataclass(frozen=True)
class EllipsoidalEarth:
    """An oblate ellipsoid of revolution, spinning about its minor axis.

    Parameters: ``semi_major_axis`` ``a`` [m], ``flattening`` ``f = (a - b)/a``
    [-] (0 for a sphere), ``rotation_rate`` [rad/s] (0: non-rotating).
    Geodetic latitude is the angle of the ellipsoid normal to the equator; the
    height is measured along that normal.
    """

    semi_major_axis: float = WGS84_A
    flattening: float = WGS84_F
    rotation_rate: float = WGS84_OMEGA

    def __post_init__(self):
        if not (np.isfinite(self.semi_major_axis) and self.semi_major_axis > 0):
            raise InputError(f"semi_major_axis must be a finite length > 0 [m], got {self.semi_major_axis!r}")
        if not (0.0 <= self.flattening < 1.0):
            raise InputError(f"flattening must be in [0, 1), got {self.flattening!r}; "
                             "use 0 for a sphere, 1/298.257223563 for WGS-84")
        if not np.isfinite(self.rotation_rate):
            raise InputError(f"rotation_rate must be finite [rad/s], got {self.rotation_rate!r}")

    # -- shape --------------------------------------------------------------
    @property
    def semi_minor_axis(self) -> float:
        """Polar radius ``b = a (1 - f)`` [m]."""
        return self.semi_major_axis * (1.0 - self.flattening)

    @property
    def eccentricity_squared(self) -> float:
        """First eccentricity squared ``e^2 = f (2 - f)`` [-]."""
        return self.flattening * (2.0 - self.flattening)

    @property
    def rotating(self) -> bool:
        """True when ``rotation_rate != 0``."""
        return self.rotation_rate != 0.0

    def prime_vertical_radius(self, latitude) -> np.ndarray:
        """Radius of curvature in the prime vertical ``N = a / sqrt(1 - e^2 sin^2 lat)`` [m]."""
        s = np.sin(np.asarray(latitude, dtype=float))
        return self.semi_major_axis / np.sqrt(1.0 - self.eccentricity_squared * s * s)

    def meridian_radius(self, latitude) -> np.ndarray:
        """Meridian radius of curvature ``M = a (1 - e^2) / (1 - e^2 sin^2 lat)^1.5`` [m]."""
        s = np.sin(np.asarray(latitude, dtype=float))
        e2 = self.eccentricity_squared
        return self.semi_major_axis * (1.0 - e2) / (1.0 - e2 * s * s) ** 1.5

    # -- conversions ----------------------------------------------------------
    def ecef_from_geodetic(self, latitude, longitude, height) -> np.ndarray:
        """ECEF position (..., 3) [m] of geodetic latitude, longitude [rad] and height [m].

        ``x = (N + h) cos lat cos lon``, ``y = (N + h) cos lat sin lon``,
        ``z = (N (1 - e^2) + h) sin lat`` (NIMA TR8350.2, 3rd ed., ch. 4).
        """
        lat, lon, h = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (latitude, longitude, height)))
        n = self.prime_vertical_radius(lat)
        cf = np.cos(lat)
        return np.stack([(n + h) * cf * np.cos(lon), (n + h) * cf * np.sin(lon),
                         (n * (1.0 - self.eccentricity_squared) + h) * np.sin(lat)], axis=-1)

    def geodetic_from_ecef(self, r_ecef) -> tuple:
        """Geodetic ``(latitude, longitude, height)`` [rad, rad, m] of ECEF positions (..., 3) [m].

        Bowring's iteration on the reduced latitude (B. R. Bowring, "Transformation
        from spatial to geographical coordinates", Survey Review 23(181), 1976),
        repeated until the latitude changes by < 1e-15 rad (two passes near the
        Earth); the height is ``p cos lat + z sin lat - a sqrt(1 - e^2 sin^2 lat)``,
        exact for the latitude found and well conditioned at the poles. Longitude
        is in (-pi, pi]; on the spin axis it is 0. The centre of the Earth has no
        geodetic coordinates: :class:`InputError`.
        """
        r = as_vectors3("r_ecef", r_ecef)
        x, y, z = r[..., 0], r[..., 1], r[..., 2]
        p = np.hypot(x, y)
        if np.any((p == 0.0) & (z == 0.0)):
            raise InputError("r_ecef contains the Earth's centre [0, 0, 0], which has no geodetic "
                             "latitude or height; pass positions away from the centre")
        a, b, e2 = self.semi_major_axis, self.semi_minor_axis, self.eccentricity_squared
        ep2 = e2 / (1.0 - e2)
        beta = np.arctan2(z, (1.0 - self.flattening) * p)
        lat = np.arctan2(z, p)
        for _ in range(8):
            sb, cb = np.sin(beta), np.cos(beta)
            new = np.arctan2(z + ep2 * b * sb**3, p - e2 * a * cb**3)
            done = np.max(np.abs(new - lat)) < 1e-15
            lat = new
            if done:
                break
            beta = np.arctan2((1.0 - self.flattening) * np.sin(lat), np.cos(lat))
        sf = np.sin(lat)
        h = p * np.cos(lat) + z * sf - a * np.sqrt(1.0 - e2 * sf * sf)
        lon = np.arctan2(y, x)
        return lat[()], lon[()], h[()]

    def dcm_ned_from_ecef(self, latitude, longitude) -> np.ndarray:
        """``C_ne`` (..., 3, 3): ECEF -> NED at geodetic latitude, longitude [rad].

        Rows are the north, east and down unit vectors in ECEF:
        ``[[-sf cl, -sf sl, cf], [-sl, cl, 0], [-cf cl, -cf sl, -sf]]``.
        """
        return _dcm_ned_from_ecef(latitude, longitude)


class WGS84Earth(EllipsoidalEarth):
    """The WGS-84 ellipsoid: ``a = 6 378 137 m``, ``1/f = 298.257223563``,
    ``omega = 7.292115e-5 rad/s`` (NIMA TR8350.2, 3rd ed., ch. 3); ``rotating=False``
    sets ``rotation_rate = 0``."""

    def __init__(self, rotating: bool = True):
        super().__init__(WGS84_A, WGS84_F, WGS84_OMEGA if rotating else 0.0)

    def __repr__(self) -> str:
        return f"WGS84Earth(rotating={self.rotating})"


class SphericalEarth(EllipsoidalEarth):
    """A spherical Earth of ``radius`` [m] (default the WGS-84 equatorial radius), spinning at
    the WGS-84 rate when ``rotating`` (or at ``rotation_rate`` [rad/s] if given). Geodetic and
    geocentric latitude coincide; the height is ``|r| - radius``."""

    def __init__(self, rotating: bool = True, radius: float = WGS84_A, rotation_rate: float | None = None):
        rate = (WGS84_OMEGA if rotation_rate is None else float(rotation_rate)) if rotating else 0.0
        super().__init__(float(radius), 0.0, rate)

    @property
    def radius(self) -> float:
        """Radius [m]."""
        return self.semi_major_axis

    def __repr__(self) -> str:
        return f"SphericalEarth(rotating={self.rotating}, radius={self.radius!r})"


# --------------------------------------------------------------------------- flat
@dataclass(frozen=True)
class FlatEarth:
    """Flat, non-rotating Earth (the textbook default).

    The "ECEF" position is ``[north, east, down]`` [m] from an origin on the
    surface at ``origin_latitude``, ``origin_longitude`` [rad]; the height is
    ``-down``. Latitude and longitude are labels only, mapped with the radius
    ``radius`` [m]: ``lat = lat0 + north / R``, ``lon = lon0 + east / (R cos lat0)``.
    NED axes are the same at every point (``C_ne = I``).
    """

    origin_latitude: float = 0.0
    origin_longitude: float = 0.0
    radius: float = WGS84_A
    rotation_rate: float = 0.0

    def __post_init__(self):
        if self.rotation_rate != 0.0:
            raise InputError(f"FlatEarth cannot rotate: rotation_rate must be 0, got {self.rotation_rate!r}; "
                             "use SphericalEarth or WGS84Earth for a rotating Earth")
        if abs(np.cos(self.origin_latitude)) < 1e-9:
            raise InputError(f"FlatEarth origin_latitude = {self.origin_latitude!r} rad is at a pole, where "
                             "longitude labels are undefined; choose an origin off the poles")

    def ecef_from_geodetic(self, latitude, longitude, height) -> np.ndarray:
        """``[north, east, down]`` [m] from the origin."""
        lat, lon, h = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (latitude, longitude, height)))
        return np.stack([(lat - self.origin_latitude) * self.radius,
                         (lon - self.origin_longitude) * self.radius * np.cos(self.origin_latitude), -h], axis=-1)

    def geodetic_from_ecef(self, r_ecef) -> tuple:
        """``(latitude, longitude, height)`` of ``[north, east, down]`` [m]."""
        r = as_vectors3("r_ecef", r_ecef)
        lat = self.origin_latitude + r[..., 0] / self.radius
        lon = self.origin_longitude + r[..., 1] / (self.radius * np.cos(self.origin_latitude))
        return lat[()], lon[()], (-r[..., 2])[()]

    def dcm_ned_from_ecef(self, latitude, longitude) -> np.ndarray:
        """The identity (..., 3, 3): the flat Earth's axes are NED everywhere."""
        shape = np.broadcast_shapes(np.shape(latitude), np.shape(longitude))
        return np.broadcast_to(np.eye(3), shape + (3, 3)).copy()
