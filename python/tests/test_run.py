"""vbi.run against `vbi run`: the same columns and the same doubles, the same run.json, and the
command line's errors as ValueError / RuntimeError naming the key or the step."""
import json
import math
import threading
import time

import numpy as np
import pytest

import vbi
from conftest import assert_same_numbers, cli_args, read_csv, run_cli

CASES = {
    # text keys for the CLI, and the same keys as Python values for the module
    "quarter_car_class_a_psd": (
        {"vehicle.model": "quarter_car", "road.profile": "iso8608", "road.class": "A",
         "road.seed": "3", "vehicle.start": "-5", "bridge.damping_ratio": "0.03",
         "output.psd": "axle1_acc,bridge_mid_acc,contact1_force"},
        {"vehicle.model": "quarter_car", "road.profile": "iso8608", "road.class": "A",
         "road.seed": 3, "vehicle.start": -5.0, "bridge.damping_ratio": 0.03,
         "output.psd": ["axle1_acc", "bridge_mid_acc", "contact1_force"]}),
    "half_car_defaults": ({}, {}),
    "moving_force_newmark_two_spans": (
        {"vehicle.model": "moving_force", "solver.integrator": "newmark", "bridge.spans": "10,12",
         "bridge.damage": "4:6:0.7", "solver.dt": "0.002"},
        {"vehicle.model": "moving_force", "solver.integrator": "newmark", "bridge.spans": [10, 12],
         "bridge.damage": "4:6:0.7", "solver.dt": 0.002}),
    "quarter_car_bathe": (
        {"vehicle.model": "quarter_car", "solver.integrator": "bathe", "solver.bathe_gamma": "0.4"},
        {"vehicle.model": "quarter_car", "solver.integrator": "bathe", "solver.bathe_gamma": 0.4}),
    "half_car_generalized_alpha": (
        {"solver.integrator": "generalized_alpha", "solver.rho_inf": "0.6"},
        {"solver.integrator": "generalized_alpha", "solver.rho_inf": 0.6}),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_run_equals_cli(case, vbi_exe, tmp_path):
    cli_keys, py_keys = CASES[case]
    run_cli(vbi_exe, "run", "--out", tmp_path, *cli_args(cli_keys))
    out = vbi.run(py_keys)

    header, columns = read_csv(tmp_path / "history.csv")
    assert list(out["history"]) == header
    for name in header:
        assert out["history"][name].dtype == np.float64
        assert_same_numbers(columns[name], out["history"][name], f"history {name}")

    if (tmp_path / "psd.csv").exists():
        header, columns = read_csv(tmp_path / "psd.csv")
        assert list(out["psd"]) == header
        for name in header:
            assert_same_numbers(columns[name], out["psd"][name], f"psd {name}")
    else:
        assert out["psd"] is None

    manifest = json.loads((tmp_path / "run.json").read_text())
    for m in (manifest, out["metadata"]):
        assert m.pop("wall_time_s") >= 0
    # run.json's config holds each key as written: "-5" on the command line, "-5.0" from the
    # float -5.0; the same numbers.
    cli_config, py_config = manifest.pop("config"), out["metadata"].pop("config")
    assert list(py_config) == list(cli_config)
    for k, text in cli_config.items():
        if py_config[k] != text:
            assert [float(x) for x in py_config[k].split(",")] == \
                [float(x) for x in text.split(",")], k
    assert out["metadata"] == manifest  # json.loads: every number is the CLI's double
    assert set(out["units"]) == set(out["history"])


def test_units_of_columns():
    out = vbi.run({"vehicle.model": "quarter_car"})
    assert out["units"]["axle1_acc"] == "m/s^2"
    assert out["units"]["bridge_mid_disp"] == "m"
    assert out["units"]["contact1_force"] == "N"
    assert out["units"]["t"] == "s"


def test_config_file_and_keys(vbi_exe, tmp_path):
    ini = tmp_path / "run.ini"
    ini.write_text("[vehicle]\nmodel = quarter_car\nspeed = 15\n")
    out = vbi.run({"vehicle.speed": 25}, config=str(ini))
    assert out["metadata"]["config"]["vehicle.model"] == "quarter_car"
    assert out["metadata"]["config"]["vehicle.speed"] == "25"  # the keys win, as on the CLI


def cli_error(exe, tmp_path, keys):
    r = run_cli(exe, "run", "--out", tmp_path / "never", *cli_args(keys), check=False)
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip()
    assert line.startswith("vbi: error: ")
    return line[len("vbi: error: "):]


@pytest.mark.parametrize("keys, key", [
    ({"bridge.spans": "-15"}, "bridge.spans"),                   # InputError while reading
    ({"bridge.elements_per_span": "0"}, "bridge.elements_per_span"),
    ({"vehicle.model": "bicycle"}, "vehicle.model"),
    ({"vehicle.model": "quarter_car", "output.psd": "axle_difference"}, "output.psd"),  # SpecError
    ({"solver.integrator": "newmark", "solver.newmark_beta": "0.1666666667", "solver.dt": "0.01"},
     None),                                                      # unstable explicit step
    ({"solver.integrator": "central_difference"}, "solver.dt"),  # above 2/omega_max
    ({"bridge.elements_per_span": "10000000"}, None),            # refused by --max-memory
])
def test_input_error_is_value_error_naming_the_key(keys, key, vbi_exe, tmp_path):
    expected = cli_error(vbi_exe, tmp_path, keys)
    with pytest.raises(ValueError) as info:
        vbi.run(keys)
    assert isinstance(info.value, vbi.InputError)
    assert str(info.value) == expected
    assert str(info.value).startswith(info.value.key)
    if key is not None:
        assert info.value.key == key


def test_unknown_key():
    # The CLI's parser says `--bridge.colour: unknown option or key`; a dict has no `--`: the
    # message is Config's, as for a key set in code, naming the key as given.
    with pytest.raises(ValueError, match=r"^bridge\.colour = 'red': unknown key") as info:
        vbi.run({"bridge.colour": "red"})
    assert info.value.key == "bridge.colour"


def test_bridge_spans_negative():
    with pytest.raises(ValueError, match=r"^bridge\.spans = '-15': ") as info:
        vbi.run({"bridge.spans": "-15"})
    assert info.value.key == "bridge.spans"
    with pytest.raises(ValueError, match=r"^bridge\.spans = '-15'"):
        vbi.run({"bridge.spans": -15})


def test_numerical_error_is_runtime_error_with_the_step(vbi_exe, tmp_path):
    keys = {"vehicle.start": "-1", "solver.integrator": "ida", "solver.rtol": "1e-300",
            "solver.atol": "1e-300"}
    r = run_cli(vbi_exe, "run", "--out", tmp_path, *cli_args(keys), check=False)
    assert r.returncode == 3, r.stderr
    with pytest.raises(RuntimeError) as info:
        vbi.run(keys)
    assert isinstance(info.value, vbi.NumericalError)
    assert r.stderr.strip() == "vbi: numerical failure: " + str(info.value)
    if info.value.step >= 0:
        assert f"at step {info.value.step}" in str(info.value)


def test_key_text_is_what_the_command_line_reads():
    assert vbi.key_text("vehicle.speed", 20) == "20"
    assert vbi.key_text("vehicle.speed", 20.0) == "20.0"
    assert vbi.key_text("solver.dt", 0.1 + 0.2) == "0.30000000000000004"
    assert vbi.key_text("solver.dt", np.float64(1e-5)) == "1e-05"
    assert vbi.key_text("road.seed", np.int64(7)) == "7"
    assert vbi.key_text("ensemble.keep_histories", True) == "true"
    assert vbi.key_text("bridge.spans", [10, 12.5]) == "10,12.5"
    assert vbi.key_text("bridge.spans", np.array([10.0, 12.0])) == "10.0,12.0"
    assert vbi.key_text("study.levels", ["none", "6.75:8.25:0.9,1:2:0.5"]) == \
        "none | 6.75:8.25:0.9,1:2:0.5"
    assert vbi.key_text("study.axis.vehicle.speed", (15, 20)) == "15 | 20"
    assert vbi.key_text("road.psd_level", None) == ""
    with pytest.raises(TypeError, match="vehicle.speed"):
        vbi.key_text("vehicle.speed", {"a": 1})
    with pytest.raises(TypeError):
        vbi.run({1: "x"})


def test_float_keys_read_as_the_same_double():
    speed = 0.1 + 19.9  # not a short decimal
    out = vbi.run({"vehicle.model": "moving_force", "vehicle.speed": speed})
    assert float(out["metadata"]["config"]["vehicle.speed"]) == speed


def test_as_frame():
    pandas = pytest.importorskip("pandas")
    out = vbi.run({"vehicle.model": "quarter_car", "output.psd": "axle1_acc"}, as_frame=True)
    assert isinstance(out["history"], pandas.DataFrame)
    assert list(out["history"].columns)[:2] == ["t", "x_front"]
    assert isinstance(out["psd"], pandas.DataFrame)


def test_the_gil_is_released_while_a_crossing_runs():
    keys = {"vehicle.model": "half_car", "solver.dt": "0.00001", "vehicle.start": "-10"}
    result = {}
    worker = threading.Thread(target=lambda: result.update(vbi.run(keys)))
    start = time.perf_counter()
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    elapsed = time.perf_counter() - start
    assert "history" in result
    # The main thread kept running while C++ did: with the GIL held it would have been stalled
    # for the whole crossing.
    assert elapsed > 0.1 and ticks > 0.2 * elapsed / 0.002, (elapsed, ticks)


def test_history_is_finite_and_starts_at_zero():
    out = vbi.run({"vehicle.model": "quarter_car"})
    t = out["history"]["t"]
    assert t[0] == 0.0 and np.all(np.diff(t) > 0)
    assert all(np.all(np.isfinite(v)) for v in out["history"].values())
    assert math.isclose(out["metadata"]["end_time_s"], t[-1], rel_tol=0, abs_tol=1e-9)
