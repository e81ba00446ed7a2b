"""The foundation CLI: --version, list, show, atmosphere (text and --json)."""

import json

import pytest

from phugoid import __version__
from phugoid.cli.main import main
from phugoid.units import FT


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert __version__ in capsys.readouterr().out


def test_list_json(capsys):
    code, out, _ = run(capsys, "list", "--json")
    assert code == 0
    rows = json.loads(out)
    ids = {r["id"] for r in rows}
    assert {"cessna-182", "navion", "b747-etkin", "b747-200-fc1"} <= ids
    assert all(r["name"] and r["source"] for r in rows)


def test_show_json_has_si_values(capsys):
    code, out, _ = run(capsys, "show", "cessna-182", "--json")
    assert code == 0
    d = json.loads(out)
    # Roskam Part I App. B Table B1: S = 174 ft^2 = 16.165 m^2, Iyy = 1346 slug ft^2 = 1824.9 kg m^2
    assert d["geometry"]["reference_area_m2"] == pytest.approx(16.1651, rel=1e-4)
    assert d["mass"]["Iyy_kg_m2"] == pytest.approx(1824.93, rel=1e-4)
    cond = d["conditions"][0]
    assert cond["derivatives"]["Cm_q"] == -12.4
    assert cond["dynamic_pressure_Pa"] == pytest.approx(49.6 * 47.880259, rel=5e-3)


def test_show_text_and_file_path(capsys, tmp_path):
    code, out, _ = run(capsys, "show", "navion")
    assert code == 0 and "Navion" in out and "Cm_alpha" in out
    bad = tmp_path / "bad.toml"
    bad.write_text('format = "phugoid-aircraft"\nformat_version = 1\nname = "x"\n')
    code, _, err = run(capsys, "show", str(bad))
    assert code == 1 and "bad.toml" in err and "missing required key 'mass'" in err


def test_atmosphere_json(capsys):
    code, out, _ = run(capsys, "atmosphere", "11km", "--json")
    assert code == 0
    d = json.loads(out)
    # U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), Table I, geometric altitude 11 000 m
    # (geopotential 10 981 m): T = 216.774 K, p = 2.2699E+04 Pa
    assert d["temperature_K"] == pytest.approx(216.774, abs=0.001)
    assert d["pressure_Pa"] == pytest.approx(2.2699e4, rel=1e-4)
    assert set(d) >= {"temperature_K", "pressure_Pa", "density_kg_m3", "speed_of_sound_m_s",
                      "dynamic_viscosity_Pa_s"}


def test_atmosphere_errors(capsys):
    code, _, err = run(capsys, "atmosphere", "35000")
    assert code == 1 and "no unit" in err
    code, _, err = run(capsys, "atmosphere", "100km")
    assert code == 1 and "86" in err


def test_show_lists_engine_positions(capsys):
    assert main(["show", "b747-200-fc3", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [p[1] / FT for p in d["engine_positions_m"]] == pytest.approx([-73.5, -39.2, 39.2, 73.5], rel=1e-3)
    assert main(["show", "b747-200-fc3"]) == 0
    assert "engines (x, y, z" in capsys.readouterr().out
