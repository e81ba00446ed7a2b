"""Component-geometry values (the "D" lines of scripts/aircraft_components/*.toml) from
published Digital-DATCOM input decks.

Run from the repository root:  python scripts/datcom_deck_geometry.py [navion|learjet-24|citation-ii]

The decks are those of Greiner & Mohammed, *datcom3d* (Embry-Riddle Aeronautical University,
2008; GitHub robojafar/datcom3d): ``datcom3d_navion.m`` (feet), ``AC_Models/datcom3d_learjet.m``
(centimetres) and ``AC_Models/datcom3d_citationII550.m`` (feet). Their DATCOM namelist values
are transcribed below, in the deck's unit. DATCOM conventions (USAF Digital DATCOM manual,
Vol. I, namelists SYNTHS, BODY, WGPLNF/HTPLNF/VTPLNF, SYMFLP/ASYFLP): X aft from the nose,
Z up; CHRDR the theoretical root chord on the centreline (the fin's at its theoretical root),
SSPN the theoretical semi-span (fin height from the root), SSPNE the exposed one, SAVSI the
sweep of the chord line CHSTAT; body stations X with section areas S, half-widths R and upper
and lower ordinates ZU, ZL; control-surface spans from the centreline (fin: from its root).

Derived here: wing and tail areas of the trapezoid through the body (2 SSPN (CHRDR + CHRDTP)/2),
the fin's exposed panel, MAC positions, tail arms from the CG, heights above the body axis
(taken at mid-height of the deepest body section), fuselage widths (2 R, or the
ellipse 4 S / (pi h) where the deck gives no R), side area and volume by the trapezoidal rule,
and the two shape-model parameters of phugoid's fuselage ("D-fit"): the nose length giving the
deck's integral of width^2 ahead of the wing and the tail-cone length giving its integral of
width^2 (x - x_TE) aft of the wing (the integrals of Multhopp's method, Nelson eq. 2.33).
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.optimize import brentq

CM_PER_FT = 30.48

DECKS = {
    "navion": dict(
        unit_ft=1.0, XW=5.80, ZW=-2.12, XH=21.64, ZH=0.5, XV=23.21, ZV=0.0,
        X=[0.0, 0.314, 0.666, 2.352, 4.077, 5.449, 6.115, 6.939, 7.644, 8.311, 9.840, 11.055, 12.505, 14.191,
           17.327, 20.503, 23.639, 27.755],
        ZU=[1.019, 1.372, 1.490, 1.764, 2.038, 2.078, 2.509, 2.979, 3.136, 3.215, 3.136, 2.900, 2.470, 1.686,
            1.450, 1.215, 0.862, 0.548],
        ZL=[-1.019, -1.372, -1.490, -1.764, -2.038, -2.117, -2.156, -2.195, -2.195, -2.195, -2.195, -2.156,
            -2.117, -1.960, -1.568, -1.176, -0.862, -0.392],
        R=[1.176, 1.490, 1.568, 1.803, 1.999, 2.097, 2.156, 2.176, 2.215, 2.215, 2.195, 2.156, 2.078, 1.901,
           1.470, 1.039, 0.627, 0.078],
        S=[3.765, 6.422, 7.433, 9.992, 12.799, 13.815, 15.802, 17.685, 18.552, 18.823, 18.384, 17.130, 14.969,
           10.887, 6.881, 3.904, 2.163, 0.125],
        wing=dict(CHRDR=7.29, CHRDTP=3.73, SSPN=16.7, SSPNE=14.43, SAVSI=0.0, CHSTAT=0.25, DHDADI=8.5, TWISTA=0.0),
        ht=dict(CHRDR=5.02, CHRDTP=2.51, SSPN=6.59, SSPNE=6.19, SAVSI=6.0, CHSTAT=0.25, DHDADI=0.0),
        vt=dict(CHRDR=4.47, CHRDTP=1.88, SSPN=5.02, SSPNE=4.39, SAVSI=13.5, CHSTAT=0.25),
        aileron=dict(SPANFI=11.0, SPANFO=16.7, CHRDFI=1.0, CHRDFO=0.6),
        elevator=dict(SPANFI=0.7, SPANFO=6.586, CHRDFI=1.882, CHRDFO=0.706)),
    "learjet-24": dict(  # AC_Models/datcom3d_learjet.m, centimetres (span 2 x 541.95 cm = 35.6 ft)
        unit_ft=1.0 / CM_PER_FT, XW=583.6, ZW=0.0, ALIW=1.0, XCG=700.0, ZCG=88.0, XH=1258.6, ZH=272.0,
        XV=1068.0, ZV=96.0,
        X=[0.0, 28.0, 164.0, 244.0, 328.0, 460.0, 584.0, 656.0, 772.0, 900.0, 1156.0, 1356.0],
        ZU=[0.0, 24.0, 68.0, 124.0, 132.0, 136.0, 140.0, 140.0, 140.0, 136.0, 132.0, 120.0],
        ZL=[0.0, -16.0, -24.0, -24.0, -24.0, -20.0, -20.0, -16.0, -16.0, 0.0, 52.0, 108.0],
        S=[0.0, 1594.4, 9534.3, 17697.4, 21141.2, 21141.2, 21683.3, 19897.6, 17410.4, 13010.0, 4464.2, 191.3],
        wing=dict(CHRDR=274.0, CHRDTP=142.1, SSPN=541.95, SSPNE=456.8, SAVSI=13.0, CHSTAT=0.25, DHDADI=1.0,
                  TWISTA=0.0),
        ht=dict(CHRDR=152.3, CHRDTP=71.0, SSPN=223.5, SSPNE=213.35, SAVSI=25.0, CHSTAT=0.25, DHDADI=0.0),
        vt=dict(CHRDR=296.0, CHRDTP=155.0, SSPN=192.0, SSPNE=168.0, SAVSI=35.6, CHSTAT=0.25),
        aileron=dict(SPANFI=324.8, SPANFO=469.8, CHRDFI=43.0, CHRDFO=33.0),
        elevator=dict(SPANFI=10.0, SPANFO=223.5, CHRDFI=41.0, CHRDFO=18.0)),
    "citation-ii": dict(  # AC_Models/datcom3d_citationII550.m, feet
        unit_ft=1.0, XW=19.1, ZW=3.125, ALIW=2.5, XH=39.2, ZH=7.75, XV=32.1, ZV=5.5,
        X=[0.0, 1.0, 2.7, 6.0, 8.8, 28.5, 39.4, 44.8],
        R=[0.0, 1.25, 2.1, 2.7, 2.76, 2.7, 1.25, 0.0],
        ZU=[3.5, 4.3, 4.8, 5.5, 7.4, 7.4, 6.5, 5.7],
        ZL=[3.5, 2.5, 2.25, 2.1, 2.0, 2.2, 4.3, 5.7],
        wing=dict(CHRDR=9.4, CHRDTP=3.01, SSPN=25.85, SSPNE=23.46, SAVSI=1.3, CHSTAT=0.25, DHDADI=3.6,
                  TWISTA=-3.0),
        ht=dict(CHRDR=4.99, CHRDTP=2.48, SSPN=9.42, SSPNE=9.21, SAVSI=5.32, CHSTAT=0.25, DHDADI=9.2),
        vt=dict(CHRDR=8.3, CHRDTP=3.63, SSPN=9.42, SSPNE=8.85, SAVSI=32.3, CHSTAT=0.25),
        aileron=dict(SPANFI=15.2, SPANFO=24.0, CHRDFI=1.87, CHRDFO=1.2),
        elevator=dict(SPANFI=0.7, SPANFO=9.21, CHRDFI=1.94, CHRDFO=1.03)),
}


def panel(p: dict, x_apex: float, full_span: bool = True) -> dict:
    """Trapezoid of a DATCOM panel (deck units): area, span, taper, MAC and its quarter chord x."""
    cr, ct, s = p["CHRDR"], p["CHRDTP"], p["SSPN"]
    lam = ct / cr
    t_c = math.tan(math.radians(p["SAVSI"]))
    t_le = t_c + p["CHSTAT"] * (cr - ct) / s          # leading-edge sweep from the CHSTAT line
    mac = 2.0 / 3.0 * cr * (1 + lam + lam**2) / (1 + lam)
    y_mac = s / 3.0 * (1 + 2 * lam) / (1 + lam)
    x_le_mac = x_apex + y_mac * t_le
    area = (cr + ct) * s if full_span else 0.5 * (cr + ct) * s
    return dict(area=area, span=2 * s if full_span else s, taper=lam, mac=mac, y_mac=y_mac, x_le_mac=x_le_mac,
                x_qc=x_le_mac + 0.25 * mac, t_le=t_le)


def exposed_fin(p: dict, x_apex: float) -> dict:
    """The fin panel above the body (SSPN - SSPNE at its root): area, height, taper, root LE x."""
    cr, ct, s, se = p["CHRDR"], p["CHRDTP"], p["SSPN"], p["SSPNE"]
    t_le = math.tan(math.radians(p["SAVSI"])) + p["CHSTAT"] * (cr - ct) / s
    root = cr + (ct - cr) * (s - se) / s
    x_le = x_apex + (s - se) * t_le
    return dict(area=0.5 * (root + ct) * se, span=se, taper=ct / root, x_le=x_le, root=root)


def fuselage(d: dict, x_le_root: float, x_te_root: float, z_fin: float | None = None) -> dict:
    x, zu, zl = (np.asarray(d[k], float) for k in ("X", "ZU", "ZL"))
    h = zu - zl
    if "R" in d:
        w = 2.0 * np.asarray(d["R"], float)
        area = np.asarray(d["S"], float) if "S" in d else math.pi * w / 2.0 * h / 2.0
    else:
        area = np.asarray(d["S"], float)
        w = np.where(h > 0, 4.0 * area / (math.pi * np.where(h > 0, h, 1.0)), 0.0)
    length, wmax = x[-1], w.max()
    out = dict(length=length, max_width=wmax, max_height=h.max(), side_area=np.trapezoid(h, x),
               volume=np.trapezoid(area, x))
    fine = np.linspace(0.0, length, 4001)
    wf = np.interp(fine, x, w)

    def model(nose, tail, xx):
        s = np.asarray(xx, float)
        m = np.full_like(s, wmax)
        a = s < nose
        m[a] = wmax * np.sqrt(np.clip(1 - (1 - s[a] / nose) ** 2, 0, 1))
        c = s > length - tail
        m[c] = wmax * (1 - 0.9 * (s[c] - (length - tail)) / tail)
        return m

    ahead = fine < x_le_root
    aft = fine > x_te_root
    target_n = np.trapezoid(wf[ahead] ** 2, fine[ahead])
    target_t = np.trapezoid(wf[aft] ** 2 * (fine[aft] - x_te_root), fine[aft])
    tail0 = 0.4 * length
    nose = brentq(lambda n: np.trapezoid(model(n, tail0, fine[ahead]) ** 2, fine[ahead]) - target_n,
                  1e-3 * length, x_le_root)
    tail = brentq(lambda t: np.trapezoid(model(nose, t, fine[aft]) ** 2 * (fine[aft] - x_te_root), fine[aft])
                  - target_t, 1e-3 * length, length - nose)
    out.update(nose_length=nose, tail_length=tail)
    if z_fin is not None:
        out["depth_at_tail"] = float(np.interp(z_fin, x, h))
    out["axis_z"] = float(0.5 * (zu + zl)[np.argmax(h)])  # body axis: mid-height of the deepest section
    return out


def derive(name: str) -> dict[str, float]:
    """All derived values of deck ``name`` in feet / ft^2 / ft^3 / ratios."""
    d = DECKS[name]
    f = d["unit_ft"]
    w = panel(d["wing"], d["XW"])
    ht = panel(d["ht"], d["XH"])
    vt_full = panel(d["vt"], d["XV"], full_span=False)
    fin = exposed_fin(d["vt"], d["XV"])
    body = fuselage(d, d["XW"], d["XW"] + d["wing"]["CHRDR"], vt_full["x_qc"])
    a, e = d["aileron"], d["elevator"]

    def local_chord(p, y):
        return p["CHRDR"] + (p["CHRDTP"] - p["CHRDR"]) * y / p["SSPN"]

    out = {
        "wing.area_ft2": w["area"] * f**2, "wing.span_ft": w["span"] * f, "wing.taper": w["taper"],
        "wing.mac_ft": w["mac"] * f, "wing.x_le_mac_ft": w["x_le_mac"] * f, "wing.x_le_ft": d["XW"] * f,
        "wing.sweep_deg": d["wing"]["SAVSI"], "wing.dihedral_deg": d["wing"]["DHDADI"],
        "wing.twist_deg": d["wing"]["TWISTA"], "wing.incidence_deg": d.get("ALIW", 0.0),
        "wing.z_ft": (d["ZW"] - body["axis_z"]) * f,
        "ht.area_ft2": ht["area"] * f**2, "ht.span_ft": ht["span"] * f, "ht.taper": ht["taper"],
        "ht.sweep_deg": d["ht"]["SAVSI"], "ht.dihedral_deg": d["ht"]["DHDADI"], "ht.x_qc_ft": ht["x_qc"] * f,
        "ht.z_ft": (d["ZH"] - body["axis_z"]) * f,
        "vt.exposed_area_ft2": fin["area"] * f**2, "vt.exposed_span_ft": fin["span"] * f, "vt.taper": fin["taper"],
        "vt.sweep_deg": d["vt"]["SAVSI"], "vt.x_le_exposed_root_ft": fin["x_le"] * f,
        "vt.x_qc_ft": vt_full["x_qc"] * f,
        "vt.z_root_ft": (d["ZV"] + d["vt"]["SSPN"] - d["vt"]["SSPNE"] - body["axis_z"]) * f,
        "aileron.inner": a["SPANFI"] / d["wing"]["SSPN"], "aileron.outer": a["SPANFO"] / d["wing"]["SSPN"],
        "aileron.chord_ratio": 0.5 * (a["CHRDFI"] / local_chord(d["wing"], a["SPANFI"])
                                      + a["CHRDFO"] / local_chord(d["wing"], a["SPANFO"])),
        "elevator.inner": e["SPANFI"] / d["ht"]["SSPN"], "elevator.outer": e["SPANFO"] / d["ht"]["SSPN"],
        "elevator.chord_ratio": 0.5 * (e["CHRDFI"] / local_chord(d["ht"], e["SPANFI"])
                                       + e["CHRDFO"] / local_chord(d["ht"], e["SPANFO"])),
        "fuselage.length_ft": body["length"] * f, "fuselage.max_width_ft": body["max_width"] * f,
        "fuselage.max_height_ft": body["max_height"] * f, "fuselage.side_area_ft2": body["side_area"] * f**2,
        "fuselage.volume_ft3": body["volume"] * f**3, "fuselage.nose_length_ft": body["nose_length"] * f,
        "fuselage.tail_length_ft": body["tail_length"] * f, "fuselage.depth_at_tail_ft": body["depth_at_tail"] * f,
    }
    if "XCG" in d:
        out["cg.x_ft"] = d["XCG"] * f
        out["cg.mac_fraction"] = (d["XCG"] - w["x_le_mac"]) / w["mac"]
        out["ht.arm_ft"] = (ht["x_qc"] - d["XCG"]) * f
        out["vt.arm_ft"] = (vt_full["x_qc"] - d["XCG"]) * f
    return out


def main(argv: list[str]) -> None:
    for name in argv[1:] or list(DECKS):
        print(f"# {name}")
        for key, value in derive(name).items():
            print(f"{key:32s} {value:10.4f}")


if __name__ == "__main__":
    main(sys.argv)
