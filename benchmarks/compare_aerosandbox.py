"""Side-by-side report: phugoid's estimate, AeroSandbox's AeroBuildup and the published values.

Not a test and not a phugoid dependency. Run it with AeroSandbox in a separate venv::

    python3 -m venv /tmp/asbvenv && /tmp/asbvenv/bin/pip install -e /work/main aerosandbox
    /tmp/asbvenv/bin/python benchmarks/compare_aerosandbox.py

Last run with AeroSandbox 4.2.10 (AeroBuildup with NeuralFoil section data; about 3 s).

Aircraft: the built-in ones with a ``[components]`` table (:data:`AIRCRAFT`), each at its
first reference condition. Both tools get the same component geometry, true airspeed,
altitude, fuselage angle of attack (phugoid's trim angle), reference S, c, b (the
aircraft file's) and moment reference point (the CG).

Geometry conversion. phugoid's component frame (x aft from a datum, z up from the fuselage
reference line, FRL) and AeroSandbox's geometry axes (x aft, y right, z up) are parallel
and both in metres, so coordinates carry over unchanged:

* wing and horizontal tail: one straight-tapered panel per side (``symmetric``) from the
  root (y = 0) to the tip (y = b/2); the leading edge follows the leading-edge sweep; the
  root quarter chord lies at the surface's ``z`` (for a wing given only ``position``, the
  height the estimator assumes; for a tail without ``z``, the FRL, as the estimator
  assumes; a T-tail at its given height) and rises by y tan(dihedral) towards the tip;
  sections at incidence i (root) and i + twist (tip). AeroSandbox rotates a section
  about its leading edge, so that sits 0.25 c sin(i) above the quarter chord.
* fin: one panel in the plane of symmetry from its root chord at ``z_root`` to its tip
  at ``z_root + span``, the tip leading edge set back by span x tan(leading-edge sweep).
* airfoils: NACA 4-digit of the component's thickness ratio (0.12 when not given, as in
  phugoid's drag build-up): 24xx for the wing, symmetric 00xx for the tails.
* fuselage: elliptic sections following phugoid's plan-view width law, height = width x
  max_height / max_width, scaled so that the body's volume is the fuselage's
  ``volume_value`` (the given volume, or the shape model's). AeroBuildup treats a
  fuselage as a body of revolution of the same section areas.

Derivatives as printed: Roskam notation, per rad, in the stability axes of the reference
condition, rates made non-dimensional as p b/2V, q c/2V, r b/2V (CL1 is the lift
coefficient at the condition). AeroBuildup 4.2.10 (``run_with_stability_derivatives``)
gives CL, CD, CY in wind axes and Cl, Cm, Cn in body axes (x forward along the FRL, y
right, z down), differentiated per rad and per non-dimensional body-axis rate; converted
here with alpha = the fuselage angle of attack:

* (Cl, Cn) and (p, r) stability = T (Cl, Cn), T (p, r) body with T = [[cos a, sin a],
  [-sin a, cos a]], so [Cl_beta, Cn_beta]_s = T [Clb, Cnb] and
  [[Cl_p, Cl_r], [Cn_p, Cn_r]]_s = T [[Clp, Clr], [Cnp, Cnr]] T^T;
* the wind-axis side force turns with beta: CY_wind = -CX_s sin(beta) + CY_s cos(beta),
  so CY_beta (stability) = CYb - CD at beta = 0;
* CL_alpha, Cm_alpha, Cm_q need no conversion (lift is wind-axis in both; y is common).

Reading the numbers: AeroBuildup applies no wing downwash or sidewash at the tails.
"""

from __future__ import annotations

import math
import sys

import numpy as np

AIRCRAFT = ("cessna-182", "navion", "b747-200-fc2", "learjet-24")
ROWS = ("CL1", "CL_alpha", "Cm_alpha", "CY_beta", "Cl_beta", "Cn_beta", "Cl_p", "Cm_q", "Cn_r")
DEFAULT_THICKNESS = 0.12  # [-] as phugoid's drag build-up assumes when thickness_ratio is not given
FUSELAGE_SECTIONS = 41


def naca(asb, thickness_ratio, cambered: bool):
    """NACA 24xx (cambered) or 00xx airfoil of the given thickness ratio [-]."""
    t = round(100 * (thickness_ratio or DEFAULT_THICKNESS))
    return asb.Airfoil(f"naca{'24' if cambered else '00'}{t:02d}")


def lifting_surface(asb, name: str, s, z_quarter_chord: float, cambered: bool):
    """A phugoid wing or horizontal tail (both sides) as an AeroSandbox Wing.

    ``z_quarter_chord`` [m] root quarter-chord height above the FRL.
    """
    airfoil = naca(asb, s.thickness_ratio, cambered)
    tan_le = math.tan(s.sweep_at(0.0))
    xsecs = []
    for eta in (0.0, 1.0):  # root, tip
        y = eta * s.span / 2.0
        chord = s.chord_at(eta)
        incidence = s.incidence + eta * s.twist
        z_le = z_quarter_chord + y * math.tan(s.dihedral) + 0.25 * chord * math.sin(incidence)
        xsecs.append(asb.WingXSec(xyz_le=[s.x_le + y * tan_le, y, z_le], chord=chord,
                                  twist=math.degrees(incidence), airfoil=airfoil))
    return asb.Wing(name=name, symmetric=True, xsecs=xsecs)


def fin(asb, v):
    """A phugoid vertical tail (one panel in the plane of symmetry) as an AeroSandbox Wing."""
    airfoil = naca(asb, v.thickness_ratio, cambered=False)
    tan_le = math.tan(v.sweep_at(0.0))
    xsecs = [asb.WingXSec(xyz_le=[v.x_le + h * tan_le, 0.0, v.z_root + h], chord=chord, airfoil=airfoil)
             for h, chord in ((0.0, v.root_chord), (v.span, v.tip_chord))]
    return asb.Wing(name="vertical tail", symmetric=False, xsecs=xsecs)


def fuselage(asb, f):
    """A phugoid fuselage as elliptic AeroSandbox sections on the FRL (see module doc)."""
    x = f.x_nose + np.linspace(0.0, f.length, FUSELAGE_SECTIONS)
    width = f.width_at(x)
    height = width * f.max_height / f.max_width
    scale = math.sqrt(f.volume_value / np.trapezoid(math.pi / 4.0 * width * height, x))
    return asb.Fuselage(name="fuselage", xsecs=[
        asb.FuselageXSec(xyz_c=[xi, 0.0, 0.0], width=scale * w, height=scale * h)
        for xi, w, h in zip(x, width, height)])


def airplane(asb, aircraft, g, wing_z: float):
    """The AeroSandbox Airplane of component geometry ``g`` with the aircraft's reference S, c, b."""
    ht = g.horizontal_tail
    return asb.Airplane(
        name=aircraft.id, xyz_ref=[g.x_cg, 0.0, g.z_cg],
        wings=[lifting_surface(asb, "wing", g.wing, wing_z, cambered=True),
               lifting_surface(asb, "horizontal tail", ht, ht.z if ht.z is not None else 0.0, cambered=False),
               fin(asb, g.vertical_tail)],
        fuselages=[fuselage(asb, g.fuselage)],
        s_ref=aircraft.geometry.area, c_ref=aircraft.geometry.chord, b_ref=aircraft.geometry.span)


def stability_axis_values(aero: dict, alpha: float) -> dict[str, float]:
    """AeroBuildup's results as the :data:`ROWS` in stability axes; ``alpha`` [rad] is the
    fuselage angle of attack (conversions in the module doc)."""
    def v(key):
        return float(np.asarray(aero[key]).ravel()[0])

    c, s = math.cos(alpha), math.sin(alpha)
    T = np.array([[c, s], [-s, c]])
    beta = T @ [v("Clb"), v("Cnb")]
    rates = T @ np.array([[v("Clp"), v("Clr")], [v("Cnp"), v("Cnr")]]) @ T.T
    return {"CL1": v("CL"), "CL_alpha": v("CLa"), "Cm_alpha": v("Cma"), "CY_beta": v("CYb") - v("CD"),
            "Cl_beta": beta[0], "Cn_beta": beta[1], "Cl_p": rates[0, 0], "Cm_q": v("Cmq"), "Cn_r": rates[1, 1]}


def main() -> int:
    try:
        import aerosandbox as asb
    except ImportError:
        print(f"compare_aerosandbox: AeroSandbox is not installed for {sys.executable}. It is not a phugoid "
              "dependency; install it in a separate venv:\n"
              "    python3 -m venv /tmp/asbvenv && /tmp/asbvenv/bin/pip install -e /work/main aerosandbox\n"
              "    /tmp/asbvenv/bin/python benchmarks/compare_aerosandbox.py", file=sys.stderr)
        return 1
    from phugoid.aero.estimation import component_geometry, estimate_aircraft
    from phugoid.io.aircraft_file import load_aircraft

    print(f"AeroSandbox {asb.__version__} AeroBuildup; derivatives per rad, stability axes of the reference "
          "condition, rates on p b/2V, q c/2V, r b/2V")
    for ac_id in AIRCRAFT:
        ac = load_aircraft(ac_id)
        cond = ac.condition()
        est = estimate_aircraft(ac)
        plane = airplane(asb, ac, component_geometry(ac), est.configuration.wing_z)
        op = asb.OperatingPoint(atmosphere=asb.Atmosphere(altitude=cond.flight.altitude),  # [m]
                                velocity=cond.flight.airspeed,  # TAS [m/s]
                                alpha=math.degrees(est.alpha_trim), beta=0.0)  # [deg]
        aero = asb.AeroBuildup(airplane=plane, op_point=op).run_with_stability_derivatives()
        asb_values = stability_axis_values(aero, est.alpha_trim)

        print(f"\n{ac.name}  (M {cond.flight.mach:.3f}, alpha {math.degrees(est.alpha_trim):.2f} deg)")
        print(f"{'derivative':12s} {'phugoid':>10s} {'AeroBuildup':>12s} {'published':>10s}")
        for name in ROWS:
            print(f"{name:12s} {getattr(est.derivatives, name):10.4f} {asb_values[name]:12.4f} "
                  f"{getattr(cond.derivatives, name):10.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
