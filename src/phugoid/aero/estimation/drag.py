"""Drag polar estimate: CD = CD0 + CL^2/(pi A e) + CD_wave.

* CD0 by the component build-up of Raymer, *Aircraft Design: A Conceptual Approach*
  (4th ed., AIAA 2006) sec. 12.5: sum of Cf FF Q S_wet / S, turbulent flat-plate skin
  friction Cf = 0.455 / ((log10 Re)^2.58 (1 + 0.144 M^2)^0.65) (eq. 12.27), form factors
  of eq. 12.30 (lifting surfaces) and 12.31 (fuselage), interference factors Q of sec.
  12.5.5, plus leakage and protuberance allowances (Raymer table 12.9 mid values: 7.5 %
  propeller aircraft, 3.5 % jets) and the user's ``extra_drag_area``.
* Oswald factor e: Raymer eq. 12.48 (straight wing) and 12.49 (LE sweep > 30 deg).
* Wave drag: Korn's equation for the drag-divergence Mach number with Lock's fourth-power
  law (Mason, *Transonic aerodynamics of airfoils and wings*, Virginia Tech notes, after
  Korn 1975 and Lock): M_dd = k_A/cos L - (t/c)/cos^2 L - CL/(10 cos^3 L),
  M_crit = M_dd - (0.1/80)^(1/3), CD_wave = 20 (M - M_crit)^4 for M > M_crit, k_A = 0.87.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .geometry import AircraftGeometry

KORN_TECHNOLOGY_FACTOR = 0.87


@dataclass(frozen=True)
class DragPolar:
    """CD0 [-] with its components, Oswald factor e [-] and the wave-drag model."""

    CD0: float
    components: dict
    oswald: float
    aspect_ratio: float
    sweep: float
    thickness_ratio: float

    def divergence_mach(self, CL: float) -> float:
        """Drag-divergence Mach number at ``CL`` [-] (Korn's equation)."""
        c = math.cos(self.sweep)
        return KORN_TECHNOLOGY_FACTOR / c - self.thickness_ratio / c**2 - CL / (10.0 * c**3)

    def wave(self, mach: float, CL: float) -> float:
        """Wave drag coefficient [-] (Korn-Lock)."""
        m_cr = self.divergence_mach(CL) - (0.1 / 80.0) ** (1.0 / 3.0)
        return 20.0 * (mach - m_cr) ** 4 if mach > m_cr else 0.0

    def CD(self, CL: float, mach: float = 0.0) -> float:
        """Total drag coefficient at ``CL`` and ``mach`` [-]."""
        return self.CD0 + CL**2 / (math.pi * self.aspect_ratio * self.oswald) + self.wave(mach, CL)

    def CD_u(self, CL: float, mach: float) -> float:
        """M dCD/dM at constant CL [-] (Roskam's CD_u), by central difference."""
        h = 1e-4
        return mach * (self.wave(mach + h, CL) - self.wave(max(mach - h, 0.0), CL)) / (2 * h)

    def CD_alpha(self, CL: float, CL_alpha: float) -> float:
        """dCD/dalpha = 2 CL CL_alpha / (pi A e) [1/rad]."""
        return 2.0 * CL * CL_alpha / (math.pi * self.aspect_ratio * self.oswald)


def _cf(reynolds: float, mach: float) -> float:
    return 0.455 / (math.log10(reynolds) ** 2.58 * (1.0 + 0.144 * mach**2) ** 0.65)


def _ff_surface(tc: float, sweep_max_t: float, mach: float) -> float:
    return (1.0 + 0.6 / 0.3 * tc + 100.0 * tc**4) * (1.34 * mach**0.18 * math.cos(sweep_max_t) ** 0.28)


def drag_polar(geometry: AircraftGeometry, *, S: float, density: float, airspeed: float, viscosity: float,
               mach: float, notes: list | None = None) -> DragPolar:
    """Component drag build-up at the flight condition (``density`` [kg/m^3], ``airspeed`` [m/s],
    dynamic ``viscosity`` [Pa s]); ``S`` reference area [m^2]. Defaults applied are
    appended to ``notes``."""
    notes = notes if notes is not None else []
    g = geometry
    w, ht, vt, fus = g.wing, g.horizontal_tail, g.vertical_tail, g.fuselage
    m = max(mach, 0.05)  # Raymer's FF has M^0.18; at very low Mach use 0.05
    comps = {}

    def surface(name, surf, area_exposed, mac, q):
        tc = surf.thickness_ratio
        if tc is None:
            tc = 0.12
            notes.append(f"{name}.thickness_ratio not given: 0.12 used for the drag build-up")
        re = density * airspeed * mac / viscosity
        s_wet = area_exposed * (1.977 + 0.52 * tc)
        comps[name] = _cf(re, mach) * _ff_surface(tc, surf.sweep_at(0.3), m) * q * s_wet / S
        return tc

    exposed = w.area - fus.max_width * w.chord_at(fus.max_width / w.span)
    tc_w = surface("wing", w, exposed, w.mac, 1.0)
    surface("horizontal_tail", ht, ht.area, ht.mac, 1.04)
    surface("vertical_tail", vt, vt.area, vt.mac, 1.04)
    d = math.sqrt(fus.max_width * fus.max_height)
    f = fus.length / d
    top = fus._integral(1)
    s_wet_f = 3.4 * (top + fus.side_area_value) / 2.0
    re_f = density * airspeed * fus.length / viscosity
    comps["fuselage"] = _cf(re_f, mach) * (1.0 + 60.0 / f**3 + f / 400.0) * s_wet_f / S
    base = sum(comps.values())
    leak = 0.035 if g.propulsion.kind == "jet" else 0.075
    comps["leakage and protuberances"] = leak * base
    if g.extra_drag_area:
        comps["extra drag area"] = g.extra_drag_area / S
    cd0 = sum(comps.values())

    a = w.aspect_ratio
    lam_le = w.sweep_at(0.0)
    if lam_le > math.radians(30.0):
        e = 4.61 * (1 - 0.045 * a**0.68) * math.cos(lam_le) ** 0.15 - 3.1
    else:
        e = 1.78 * (1 - 0.045 * a**0.68) - 0.64
    return DragPolar(cd0, comps, e, a, w.sweep_at(0.25), tc_w)
