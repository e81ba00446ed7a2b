"""``phugoid tf AIRCRAFT --input elevator --output pitch``: a transfer function."""

from __future__ import annotations

from .arguments import add_aircraft_arguments

LONGITUDINAL_INPUTS = ("elevator", "thrust")
LATERAL_INPUTS = ("aileron", "rudder")


def register(sub) -> None:
    p = sub.add_parser("tf", help="transfer function output/input: polynomials, zeros, poles, time-constant form")
    add_aircraft_arguments(p)
    p.add_argument("--input", required=True, help="elevator, thrust, aileron or rudder")
    p.add_argument("--output", required=True,
                   help="u, alpha, q, theta (pitch), gamma, nz; beta, p, r, phi (bank), psi (heading), ny")
    p.add_argument("--json", action="store_true", help="print JSON (SI units, radians)")
    p.set_defaults(func=run)


def model_for_input(ac, condition, input_name: str, output_name: str = ""):
    """The small-perturbation model of the axis that ``input_name`` drives (with psi when asked for)."""
    from ..analysis.small_perturbation import lateral_model, longitudinal_model
    from ..analysis.transfer import resolve
    from ..errors import InputError

    name = resolve(input_name)
    if name in LONGITUDINAL_INPUTS:
        return longitudinal_model(ac, condition)
    if name in LATERAL_INPUTS:
        return lateral_model(ac, condition, psi=resolve(output_name) == "psi")
    raise InputError(f"--input {input_name!r}: choose one of {LONGITUDINAL_INPUTS + LATERAL_INPUTS}")


def run(args) -> int:
    from ..analysis.transfer import transfer_function
    from ..io.aircraft_file import load_aircraft
    from .output import print_json

    ac = load_aircraft(args.aircraft)
    model = model_for_input(ac, args.condition, args.input, args.output)
    tf = transfer_function(model, args.input, args.output)
    denominator = "D1(s)" if tf.input_name in LONGITUDINAL_INPUTS else "D2(s)"
    if args.json:
        data = tf.to_dict()
        data.update(aircraft=ac.id or ac.name, condition=ac.condition(args.condition).name,
                    denominator_name=denominator)
        print_json(data)
    else:
        print(f"{ac.name}, condition {ac.condition(args.condition).name}")
        print(f"denominator {denominator} (monic), numerator in {tf.output_unit}/{tf.input_unit} per s^k")
        print(tf)
    return 0
