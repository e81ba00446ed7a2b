"""Sensitivity through geometry -> derivatives -> modes, checked with physical scalings."""

import pytest

from phugoid.analysis.sensitivity import METRICS, modes_from_geometry, sensitivity
from phugoid.io.aircraft_file import load_aircraft
from phugoid.io.geometry_file import attach_components
from tests.unit.test_estimation_geometry import read


@pytest.fixture(scope="module")
def aircraft():
    return attach_components(load_aircraft("cessna-182"), read())


@pytest.fixture(scope="module")
def result(aircraft):
    return sensitivity(aircraft)


def entry(res, mode, metric, param):
    return next(e for e in res.entries if (e.mode, e.metric, e.parameter) == (mode, metric, param))


def test_one_call_geometry_to_modes(aircraft):
    modes, est = modes_from_geometry(aircraft)
    assert {"short_period", "phugoid"} <= set(modes.longitudinal.names)
    assert {"roll", "dutch_roll", "spiral"} <= set(modes.lateral.names)
    assert est.derivatives.Cm_alpha < 0


def test_inertia_scalings(result):
    assert result.notes == ()  # all five classic modes identified
    # short period: wn^2 ~ (Z_a M_q/U - M_a), both moment terms ~ 1/Iyy -> elasticity -1/2 (Etkin sec. 6.6)
    assert entry(result, "short_period", "natural_frequency_rad_s", "Iyy").elasticity == pytest.approx(-0.5, abs=0.08)
    # roll subsidence: tau = -Ixx / L_p-dimensional ~ Ixx -> elasticity +1
    assert entry(result, "roll", "time_constant_s", "Ixx").elasticity == pytest.approx(1.0, abs=0.15)
    # Izz hardly changes the short period
    assert abs(entry(result, "short_period", "natural_frequency_rad_s", "Izz").elasticity) < 1e-6


def test_cg_and_tail_trends(result):
    # an aft CG lowers the pitch stiffness and so the short-period frequency; a bigger fin stiffens the Dutch roll;
    # a longer tail arm adds pitch damping (Cm_q tail term ~ l_t^2) faster than stiffness (~ l_t): damping rises.
    # (The tail-area effect on damping nearly cancels for this geometry, so it is not a robust trend to assert.)
    assert entry(result, "short_period", "natural_frequency_rad_s", "cg_position").derivative < 0
    assert entry(result, "dutch_roll", "natural_frequency_rad_s", "vtail_area").elasticity > 0
    assert entry(result, "short_period", "damping_ratio", "htail_arm").elasticity > 0


def test_ranking_and_tornado(result):
    ranked = result.ranked()
    el = [abs(e.elasticity) for e in ranked]
    assert el == sorted(el, reverse=True) and len(ranked) > 50
    t = result.tornado("dutch_roll", "natural_frequency_rad_s")
    swings = [abs(hi - lo) for _, lo, hi in t]
    assert swings == sorted(swings, reverse=True)
    assert set(result.baseline["short_period"]) == set(METRICS)
    with pytest.raises(ValueError, match="no sensitivity data"):
        result.tornado("nonexistent", "damping_ratio")
    d = result.to_dict()
    assert d["entries"][0]["parameter"] == ranked[0].parameter


def test_inertia_variations_of_a_nearly_flat_airplane():
    # Roskam's Learjet 24 sits at the triangle limit (Izz ~ Ixx + Iyy): scaling Ixx down by the
    # central-difference step leaves the rule, which a hypothetical variation may do
    # (with its estimated Cn_beta of about 0 the lateral modes are not identified, so the
    # longitudinal ones carry the check)
    res = sensitivity(load_aircraft("learjet-24"))
    assert entry(res, "short_period", "natural_frequency_rad_s", "Iyy").elasticity == pytest.approx(-0.5, abs=0.08)
    assert entry(res, "short_period", "natural_frequency_rad_s", "Ixx").elasticity == 0.0
    assert "dutch_roll" in res.notes[0] and "roll" in res.notes[0]
