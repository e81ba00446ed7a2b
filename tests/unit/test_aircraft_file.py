"""The TOML aircraft format: good files load to SI, bad files give clear errors."""

import math

import numpy as np
import pytest

from phugoid.errors import AircraftFileError
from phugoid.io.aircraft_file import load_aircraft, parse_aircraft, read_aircraft_file
from phugoid.units import FT, LBF, SLUG_FT2

GOOD = '''
format = "phugoid-aircraft"
format_version = 1
id = "test"
name = "Test aircraft"

[mass]
weight = "2650 lbf"
Ixx = "948 slug*ft^2"
Iyy = "1346 slug*ft^2"
Izz = "1967 slug*ft^2"
cg = ["0 ft", "0 ft", "0 ft"]

[geometry]
reference_area = "174 ft^2"
mean_aerodynamic_chord = "4.9 ft"
span = "36 ft"

[controls]
elevator = ["-20 deg", "15 deg"]

[[condition]]
name = "cruise"
altitude = "5000 ft"
airspeed = "220.1 ft/s"

[condition.derivatives]
CL1 = 0.307
CD1 = 0.032
CL_alpha = 4.41
Cm_alpha = -0.613
'''


def test_good_file_is_converted_to_si_once():
    ac = parse_aircraft(GOOD)
    assert ac.mass.mass == pytest.approx(2650 * LBF / 9.80665)
    assert ac.mass.Iyy == pytest.approx(1346 * SLUG_FT2)
    assert ac.geometry.area == pytest.approx(174 * FT**2)
    assert ac.controls.elevator == pytest.approx((math.radians(-20), math.radians(15)))
    c = ac.condition("cruise")
    assert c.flight.altitude == pytest.approx(5000 * FT)
    assert c.flight.airspeed == pytest.approx(220.1 * FT)
    assert c.derivatives.CL_alpha == 4.41 and c.derivatives.Cm_q == 0.0


def _mutate(old: str, new: str) -> str:
    assert old in GOOD, old
    return GOOD.replace(old, new, 1)


BAD = [
    # (description, text, fragments that the message must contain)
    ("area given in ft", _mutate('"174 ft^2"', '"174 ft"'), ["geometry.reference_area", "'174 ft'", "area"]),
    ("unknown key with suggestion", _mutate("span =", "spam ="), ["unknown key 'spam'", "did you mean 'span'"]),
    ("missing required field", _mutate('span = "36 ft"\n', ""), ["[geometry]", "missing required key 'span'"]),
    ("NaN", _mutate('"948 slug*ft^2"', '"nan slug*ft^2"'), ["mass.Ixx", "finite"]),
    ("infinite derivative", _mutate("CL_alpha = 4.41", "CL_alpha = inf"), ["CL_alpha", "finite"]),
    ("negative weight", _mutate('"2650 lbf"', '"-2650 lbf"'), ["mass.weight", "> 0"]),
    ("number without a unit", _mutate('"36 ft"', "36"), ["geometry.span", "has no unit"]),
    ("unknown unit", _mutate('"36 ft"', '"36 cubits"'), ["geometry.span", "cannot read"]),
    ("unknown derivative", _mutate("Cm_alpha", "Cm_alfa"), ["unknown derivative 'Cm_alfa'", "Cm_alpha"]),
    ("not TOML", GOOD + "\n[[[", ["not valid TOML"]),
    ("wrong format version", _mutate("format_version = 1", "format_version = 7"), ["format_version", "7"]),
    ("impossible inertia", _mutate('Izz = "1967 slug*ft^2"', 'Izz = "5000 slug*ft^2"'), ["triangle inequality"]),
    ("two airspeeds", _mutate('airspeed = "220.1 ft/s"', 'airspeed = "220.1 ft/s"\nmach = 0.2'),
     ["exactly one of airspeed"]),
    ("both mass and weight", _mutate('weight = "2650 lbf"', 'weight = "2650 lbf"\nmass = "1200 kg"'),
     ["exactly one of 'mass'"]),
    ("altitude outside the atmosphere", _mutate('"5000 ft"', '"500 km"'), ["altitude", "86"]),
    ("inverted control limits", _mutate('["-20 deg", "15 deg"]', '["15 deg", "-20 deg"]'),
     ["controls.elevator", "min < max"]),
    ("string where number expected", _mutate("CL1 = 0.307", 'CL1 = "0.307"'), ["CL1", "plain number"]),
    ("unknown notation", _mutate("CL1 = 0.307", 'notation = "british"\nCL1 = 0.307'), ["notation", "'british'"]),
    ("wrong format name", _mutate('format = "phugoid-aircraft"', 'format = "jsbsim"'), ["format", "jsbsim"]),
    ("duplicate condition", GOOD + GOOD[GOOD.index("[[condition]]"):], ["unique", "cruise"]),
    ("unknown handling class", GOOD.replace("[mass]", '[handling]\nclass = "V"\n\n[mass]', 1),
     ["[handling].class", "'V'", "I, II, II-L, II-C, III, IV"]),
    ("unknown flight-phase category", _mutate('altitude = "5000 ft"', 'altitude = "5000 ft"\ncategory = "D"'),
     ["category", "'D'", "A, B, C"]),
    ("engine position of two values", GOOD.replace("[mass]", '[propulsion]\nengines = [["0 ft", "5 ft"]]\n\n[mass]', 1),
     ["propulsion.engines[0]", "three lengths"]),
    ("engine position without a unit", GOOD.replace("[mass]", '[propulsion]\nengines = [[0, "5 ft", "0 ft"]]\n\n[mass]',
                                                    1), ["propulsion.engines[0][0]", "has no unit"]),
    ("unknown propulsion key", GOOD.replace("[mass]", '[propulsion]\nengine = []\n\n[mass]', 1),
     ["[propulsion]", "unknown key 'engine'", "did you mean 'engines'"]),
    ("induced drag without cd0", GOOD.replace("[mass]", '[performance]\noswald = 0.8\n\n[mass]', 1),
     ["[performance]", "cd0 together with k or oswald"]),
    ("thrust and power", GOOD.replace("[mass]", '[performance]\nthrust = "1000 lbf"\npower = "230 hp"\n\n[mass]', 1),
     ["[performance]", "not both"]),
    ("power without unit", GOOD.replace("[mass]", '[performance]\npower = 230\n\n[mass]', 1),
     ["performance.power", "has no unit"]),
    ("performance number as string", GOOD.replace("[mass]", '[performance]\ncl_max = "1.6"\n\n[mass]', 1),
     ["performance.cl_max", "plain number"]),
]


@pytest.mark.parametrize("label, text, fragments", BAD, ids=[b[0] for b in BAD])
def test_bad_files_name_file_key_and_value(label, text, fragments):
    with pytest.raises(AircraftFileError) as err:
        parse_aircraft(text, path="bad.toml")
    msg = str(err.value)
    assert msg.startswith("bad.toml"), msg
    for fragment in fragments:
        assert fragment in msg, f"{label}: {fragment!r} not in {msg!r}"
    assert isinstance(err.value, ValueError)


def test_handling_class_and_category_are_read():
    text = GOOD.replace("[mass]", '[handling]\nclass = "II"\n\n[mass]', 1).replace(
        'altitude = "5000 ft"', 'altitude = "5000 ft"\ncategory = "c"', 1)
    ac = parse_aircraft(text)
    assert ac.aircraft_class == "II-L" and ac.condition().category == "C"  # MIL-F-8785C 1.3: II land-based


def test_missing_file_and_unknown_id(tmp_path):
    with pytest.raises(AircraftFileError, match="file not found"):
        read_aircraft_file(tmp_path / "nope.toml")
    with pytest.raises(AircraftFileError, match="cessna-182"):
        load_aircraft("cesna-182")


def test_etkin_notation_converts_to_canonical():
    text = GOOD.replace("CL1 = 0.307\nCD1 = 0.032\nCL_alpha = 4.41\nCm_alpha = -0.613\n",
                        'notation = "etkin"\nCL1 = 0.654\nCD1 = 0.043\nCxu = -0.108\nCxa = 0.2193\n'
                        "Czu = -0.106\nCza = -4.92\nCzad = 5.896\nClda = -0.01368\n")
    d = parse_aircraft(text).condition().derivatives
    # Etkin & Reid 3rd ed. sec. 4.9 / 5.3 relations in level trim, stability axes
    assert d.CL_alpha == pytest.approx(4.92 - 0.043)
    assert d.CD_alpha == pytest.approx(0.654 - 0.2193)
    assert d.CL_alphadot == pytest.approx(-5.896)  # positive Czad is legal data
    assert d.CX_u == pytest.approx(-0.108)
    assert d.Cl_da == pytest.approx(0.01368)  # aileron convention changed


def test_engine_positions_are_read_in_si():
    ac = parse_aircraft(GOOD.replace("[mass]", '[propulsion]\nengines = [["1 ft", "-10 ft", "0.5 m"], '
                                               '["1 ft", "10 ft", "0.5 m"]]\n\n[mass]', 1), path="two.toml")
    np.testing.assert_allclose(ac.engine_positions, [[0.3048, -3.048, 0.5], [0.3048, 3.048, 0.5]], rtol=1e-12)
    assert parse_aircraft(GOOD, path="one.toml").engine_positions == ()


PERFORMANCE = GOOD.replace("[mass]", '[performance]\nsource = "test data"\ncl_max = 1.6\ncd0 = 0.027\n'
                                     'oswald = 0.8\npower = "230 hp"\nprop_efficiency = 0.8\n\n[mass]', 1)


def test_performance_table_is_read_in_si():
    perf = parse_aircraft(PERFORMANCE, path="perf.toml").performance
    assert (perf.cl_max, perf.cd0, perf.oswald, perf.prop_efficiency) == (1.6, 0.027, 0.8, 0.8)
    assert perf.power == pytest.approx(230 * 745.69987, rel=1e-6)   # mechanical horsepower, 550 ft lbf/s
    assert perf.source == "test data" and parse_aircraft(GOOD, path="g.toml").performance is None
