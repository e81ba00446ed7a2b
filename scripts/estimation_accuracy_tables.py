"""Print the tables of docs/estimation-accuracy.md: estimates against the published
derivatives, and the input uncertainty (the part of the error owed to estimated inputs).

Run from the repository root:  python scripts/estimation_accuracy_tables.py

Input uncertainty: every value of scripts/aircraft_components/<file>.toml tagged E or D-fit is
moved, one at a time, by +-10 % (lengths, areas, ratios), +-1 deg (angles) or +-2 % of the
fuselage length (positions x_le, z, z_root) or +-0.05 (control-surface span fractions, kept
within 0 and 1); the largest change of each derivative over the
two moves is root-sum-squared over the inputs, relative to the nominal estimate.
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
from pathlib import Path

from phugoid.aero.estimation import estimate_aircraft
from phugoid.io.aircraft_file import load_aircraft
from phugoid.io.geometry_file import read_component_geometry

from build_aircraft_database import component_file  # scripts/ is on the path when run as a script

ROOT = Path(__file__).resolve().parents[1]
AIRCRAFT = ("cessna-182", "navion", "b747-200-fc2", "learjet-24", "b747-200-fc3")
DERIVATIVES = ("CL_alpha", "Cm_alpha", "CL_q", "Cm_q", "CL_alphadot", "Cm_alphadot", "CL_u", "CD1", "CD_alpha",
               "CL_de", "Cm_de", "CY_beta", "Cl_beta", "Cn_beta", "CY_p", "Cl_p", "Cn_p", "CY_r", "Cl_r", "Cn_r",
               "Cl_da", "Cn_da", "CY_dr", "Cl_dr", "Cn_dr")
UNCERTAIN = re.compile(r"#\s*(E|D-fit)\b")
POSITIONS = {"x_le", "z", "z_root"}
SPAN_FRACTIONS = {"inner", "outer"}


def uncertain_inputs(ac_id: str) -> list[tuple[str, ...]]:
    """Key paths of the E and D-fit values of a component file."""
    paths, section = [], ()
    for line in component_file(ac_id).read_text().splitlines():
        head = re.match(r"\s*\[components\.?([\w.]*)\]", line)
        if head:
            section = tuple(p for p in head.group(1).split(".") if p)
        elif "=" in line and UNCERTAIN.search(line):
            paths.append(section + (line.split("=", 1)[0].strip(),))
    return paths


def moved(table: dict, path: tuple[str, ...], sign: int, body_length: float) -> dict:
    t = copy.deepcopy(table)
    node = t
    for p in path[:-1]:
        node = node[p]
    raw = node[path[-1]]
    text = str(raw).split()
    value, unit = float(text[0]), " ".join(text[1:])
    if unit == "deg":
        value += sign * 1.0
    elif path[-1] in POSITIONS:
        value += sign * 0.02 * body_length
    elif path[-1] in SPAN_FRACTIONS:
        value = min(1.0, max(0.0, value + sign * 0.05))
    else:
        value *= 1.0 + sign * 0.10
    node[path[-1]] = f"{value} {unit}" if unit else value
    return t


def main() -> None:
    results = {}
    uncertainty = {}
    for ac_id in AIRCRAFT:
        ac = load_aircraft(ac_id)
        est = estimate_aircraft(ac).derivatives
        results[ac_id] = (est, ac.condition().derivatives)
        source = tomllib.loads(component_file(ac_id).read_text())["components"]
        body = float(source["fuselage"]["length"].split()[0])
        sums = dict.fromkeys(DERIVATIVES, 0.0)
        for path in uncertain_inputs(ac_id):
            shifts = []
            for sign in (1, -1):
                g = read_component_geometry(moved(source, path, sign, body), ac_id)
                shifts.append(estimate_aircraft(ac, geometry=g).derivatives)
            for name in DERIVATIVES:
                nominal = getattr(est, name)
                if nominal:
                    worst = max(abs(getattr(s, name) - nominal) for s in shifts) / abs(nominal)
                    sums[name] += worst**2
        uncertainty[ac_id] = {k: math.sqrt(v) for k, v in sums.items()}

    print("| derivative | " + " | ".join(f"{a} est. | pub. | err." for a in AIRCRAFT) + " |")
    print("|---|" + "---|---|---|" * len(AIRCRAFT))
    for name in DERIVATIVES:
        cells = []
        for ac_id in AIRCRAFT:
            e, p = getattr(results[ac_id][0], name), getattr(results[ac_id][1], name)
            err = f"{100 * (e / p - 1):+.0f} %" if p else "–"
            cells += [f"{e:.4g}", f"{p:.4g}", err]
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()
    print("| derivative | " + " | ".join(AIRCRAFT) + " |")
    print("|---|" + "---|" * len(AIRCRAFT))
    for name in DERIVATIVES:
        print(f"| {name} | " + " | ".join(f"{100 * uncertainty[a][name]:.0f} %" for a in AIRCRAFT) + " |")


if __name__ == "__main__":
    main()
