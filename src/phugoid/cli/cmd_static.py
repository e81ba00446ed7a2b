"""``phugoid static AIRCRAFT``: neutral points, static margin, trim curve, elevator per g."""

from __future__ import annotations

from .arguments import add_aircraft_arguments


def register(sub) -> None:
    p = sub.add_parser("static", help="static stability: neutral points, static margin, trim curve")
    add_aircraft_arguments(p)
    p.add_argument("--speeds", help="comma-separated true airspeeds for the trim curve, e.g. 80kt,100kt,120kt")
    p.add_argument("--derivatives-only", action="store_true",
                   help="use the condition's derivative set even when component geometry exists")
    p.add_argument("--json", action="store_true", help="print JSON (SI units in the keys)")
    p.set_defaults(func=run)


def run(args) -> int:
    import math

    from ..analysis.static_stability import static_stability
    from ..io.aircraft_file import load_aircraft
    from ..units import KT
    from .output import print_json, quantity_arg, table

    ac = load_aircraft(args.aircraft)
    speeds = None
    if args.speeds:
        speeds = [quantity_arg(s.strip(), "speed", "--speeds") for s in args.speeds.split(",") if s.strip()]
    res = static_stability(ac, args.condition, speeds=speeds,
                           use_geometry=False if args.derivatives_only else None)
    if args.json:
        data = res.to_dict()
        data.update(aircraft=ac.id or ac.name, condition=ac.condition(args.condition).name)
        print_json(data)
        return 0
    print(f"{ac.name}\nbasis: {res.basis}\n")
    for w in res.warnings:
        print(f"WARNING: {w}")
    print(f"CL_alpha {res.CL_alpha:.4g}/rad   Cm_alpha {res.Cm_alpha:.4g}/rad")
    print(f"static margin (stick fixed) {100 * res.static_margin:.3g} % MAC")
    if res.neutral_point is not None:
        print(f"CG {100 * res.cg:.3g} % MAC, neutral point stick fixed {100 * res.neutral_point:.3g} % MAC, "
              f"stick free {100 * res.neutral_point_stick_free:.3g} % MAC "
              f"(static margin {100 * res.static_margin_stick_free:.3g} %)")
    print(f"elevator per g {math.degrees(res.elevator_per_g):.3g} deg/g\n")
    label = "" if res.absolute else " change"
    rows = [(p.airspeed / KT, p.CL, math.degrees(p.alpha), math.degrees(p.elevator),
             None if p.stabilizer is None else math.degrees(p.stabilizer)) for p in res.trim]
    print(table(rows, ("TAS [kt]", "CL", f"alpha{label} [deg]", f"elevator{label} [deg]", "stabilizer [deg]")))
    for n in res.notes:
        print(f"  note: {n}")
    return 0
