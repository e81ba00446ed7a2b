"""``phugoid estimate AIRCRAFT``: stability and control derivatives from component geometry."""

from __future__ import annotations

from .arguments import add_aircraft_arguments


def register(sub) -> None:
    p = sub.add_parser("estimate", help="estimate the derivatives from the aircraft's [components] geometry")
    add_aircraft_arguments(p, needs="[components]")
    p.add_argument("--breakdown", action="store_true", help="show every derivative's contributions and percentages")
    p.add_argument("--json", action="store_true", help="print JSON (derivatives per rad)")
    p.set_defaults(func=run)


def run(args) -> int:
    import math

    from ..aero.estimation import estimate_aircraft
    from ..io.aircraft_file import load_aircraft
    from .output import print_json, table

    ac = load_aircraft(args.aircraft)
    cond = ac.condition(args.condition)
    res = estimate_aircraft(ac, cond.name)
    published = cond.derivatives.to_dict()
    if args.json:
        data = res.to_dict()
        data.update(aircraft=ac.id or ac.name, condition=cond.name, file_derivatives=published)
        print_json(data)
        return 0
    print(f"{ac.name}\ncondition: {cond.name} (Mach {res.flight.mach:.3f}); stability axes, per rad\n")
    rows = []
    for name, b in res.breakdown.items():
        ref = published.get(name)
        err = 100.0 * (b.total - ref) / ref if ref else None
        rows.append((name, b.total, ref, err))
        if args.breakdown and len(b.items) > 1:
            for part, pct in b.percentages().items():
                rows.append((f"  {part}", b.as_dict()[part], None, None if math.isnan(pct) else f"{pct:.1f} %"))
    head = ("derivative", "estimate", "file value", "error % / share")
    print(table(rows, head))
    i = res.intermediates
    print(f"\nwing CL_alpha {i['wing_lift_slope_per_rad']:.4g}/rad, d(eps)/d(alpha) {i['deps_dalpha']:.4g}, "
          f"wing-body ac {i['wing_body_ac_mac_fraction']:.4g} MAC, CG {i['cg_mac_fraction']:.4g} MAC, "
          f"CD0 {i['CD0']:.4g}, e {i['oswald_e']:.3g}")
    if res.assumptions:
        print("\nassumptions:\n" + "\n".join(f"  - {a}" for a in res.assumptions))
    return 0
