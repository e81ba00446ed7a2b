"""``phugoid gust``: RMS response to turbulence, text and JSON, errors."""

import json

import pytest

from phugoid.analysis.gust_response import gust_response
from phugoid.cli.main import main
from phugoid.io.aircraft_file import load_aircraft


def test_json_carries_the_library_result(capsys):
    assert main(["gust", "cessna-182", "--severity", "light", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    ref = gust_response(load_aircraft("cessna-182"), severity="light")
    assert d["rms"]["nz_g"] == pytest.approx(ref.rms["nz"]) and d["rms"]["alpha_rad"] == pytest.approx(ref.rms["alpha"])
    assert d["turbulence"]["L_w_m"] == pytest.approx(1750 * 0.3048)


def test_text_and_height_option(capsys):
    assert main(["gust", "navion", "--height", "500ft"]) == 0
    out = capsys.readouterr().out
    assert "nz" in out and "deg/s" in out and "moderate turbulence" in out


def test_sea_level_condition_asks_for_a_height(capsys):
    assert main(["gust", "navion"]) != 0
    assert "--height" in capsys.readouterr().err


def test_plot_file(capsys, tmp_path):
    png = tmp_path / "psd.png"
    assert main(["gust", "cessna-182", "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
